// The exercise sources as this build lists them (01_color/color.cpp, ...; from
// exercises/CMakeLists.txt through the module recipe), so that a test that
// assembles a submission or reads every solution file covers a new exercise
// without an edit. Needs the shadelab::module_recipe target.
#pragma once

#include "shadelab_module_recipe.h"

#include <sstream>
#include <string>
#include <vector>

namespace e2e {

inline std::vector<std::string> exerciseSources() {
  std::vector<std::string> sources;
  std::stringstream list(SHADELAB_RECIPE_SOURCES);
  for (std::string source; std::getline(list, source, ';');)
    if (!source.empty()) sources.push_back(source);
  return sources;
}

}  // namespace e2e

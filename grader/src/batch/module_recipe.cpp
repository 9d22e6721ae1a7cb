#include "shadelab/grader/module_recipe.h"

#include "shadelab_module_recipe.h"

#include <sstream>

namespace shadelab::grader {

namespace {

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ';');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

const ModuleRecipe& moduleRecipe() {
  static const ModuleRecipe recipe = [] {
    ModuleRecipe r;
    r.compiler = SHADELAB_RECIPE_CXX;
    r.flags = splitList(SHADELAB_RECIPE_FLAGS);
    for (const auto& dir : splitList(SHADELAB_RECIPE_INCLUDES)) r.include_dirs.emplace_back(dir);
    for (const auto& file : splitList(SHADELAB_RECIPE_ENTRIES)) r.entry_sources.emplace_back(file);
    r.sources = splitList(SHADELAB_RECIPE_SOURCES);
    return r;
  }();
  return recipe;
}

}  // namespace shadelab::grader

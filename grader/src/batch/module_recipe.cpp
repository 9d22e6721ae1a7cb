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

std::string firstCompilerError(const std::string& output) {
  // The student's files are named relative to their folder, system and API
  // headers by absolute paths: an error in a header (after a broken line
  // before its #include) is reported only when the student's file has none.
  std::stringstream lines(output);
  std::string first_line, first_error;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("error:") != std::string::npos) {
      if (line[0] != '/') return line;
      if (first_error.empty()) first_error = line;
    }
    if (first_line.empty() && !line.empty()) first_line = line;
  }
  if (!first_error.empty()) return first_error;
  return first_line.empty() ? "the compiler failed without a message" : first_line;
}

}  // namespace shadelab::grader

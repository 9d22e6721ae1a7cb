// One module build recipe (cmake/ModuleRecipe.cmake): the flags batch grading
// and the viewer compile a student's module with are the flags CMake itself
// compiled the exercises module with, as compile_commands.json records them.
#include "shadelab/grader/module_recipe.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// CMake's command for one of the exercises module's own sources.
std::vector<std::string> cmakeCommandFor(const std::string& source) {
  std::ifstream in(fs::path(SHADELAB_BUILD_DIR) / "compile_commands.json");
  if (!in) return {};
  for (const auto& entry : nlohmann::json::parse(in)) {
    const std::string file = entry.value("file", ""), command = entry.value("command", "");
    if (file.size() < source.size() || file.compare(file.size() - source.size(), source.size(), source) != 0) continue;
    if (command.find("shadelab_exercises.dir") == std::string::npos) continue;
    std::vector<std::string> words;
    std::stringstream split(command);
    for (std::string word; split >> word;) words.push_back(word);
    return words;
  }
  return {};
}

}  // namespace

TEST(ModuleRecipe, IsWhatCMakeCompilesTheExercisesModuleWith) {
  const auto& recipe = shadelab::grader::moduleRecipe();
  ASSERT_FALSE(recipe.sources.empty());
  for (const auto& source : recipe.sources) {
    SCOPED_TRACE(source);
    const auto words = cmakeCommandFor("exercises/" + source);
    ASSERT_FALSE(words.empty()) << "no compile_commands.json entry (CMAKE_EXPORT_COMPILE_COMMANDS is on)";
    EXPECT_EQ(words.front(), recipe.compiler);
    std::vector<std::string> flags;
    for (std::size_t i = 1; i < words.size(); ++i) {
      const std::string& w = words[i];
      if (w == "-o" || w == "-c") { ++i; continue; }  // the object and the source
      if (w.rfind("-D", 0) == 0 && w.size() > 8 && w.compare(w.size() - 8, 8, "_EXPORTS") == 0) continue;  // CMake's own
      if (w.rfind("-I", 0) == 0) {
        EXPECT_NE(std::find(recipe.include_dirs.begin(), recipe.include_dirs.end(), fs::path(w.substr(2))),
                  recipe.include_dirs.end()) << w << " is not among the recipe's include folders";
        continue;
      }
      flags.push_back(w);
    }
    EXPECT_EQ(flags, recipe.flags) << "cmake/ModuleRecipe.cmake no longer matches how CMake builds modules";
  }
}

TEST(ModuleRecipe, ListsTheEntrySourcesThatExist) {
  const auto& recipe = shadelab::grader::moduleRecipe();
  ASSERT_FALSE(recipe.entry_sources.empty());
  for (const auto& e : recipe.entry_sources) EXPECT_TRUE(fs::is_regular_file(e)) << e;
}

// The grading defaults are one set of numbers: the built-in Tolerance (what
// `shadelab compare` uses without --scene), every exercise's grading.json and
// the table in docs/grading.md must say the same. They once drifted: 0.05
// built in against 0.01 everywhere else scored the same pair 0.82 and 0.095.
#include "shadelab/scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = SHADELAB_SOURCE_ROOT;

std::map<std::string, double> builtIn() {
  const shadelab::Tolerance t;
  return {{"channel_threshold", t.channel_threshold},
          {"position_tolerance", t.position_tolerance},
          {"max_failing_fraction", t.max_failing_fraction},
          {"max_rmse", t.max_rmse},
          {"zero_credit_fraction", t.zero_credit_fraction}};
}

TEST(GradingPolicy, BuiltInDefaultsEqualEveryExercisesGradingJson) {
  int files = 0;
  for (const auto& exercise : fs::directory_iterator(kRoot / "exercises")) {
    const fs::path file = exercise.path() / "grading.json";
    if (!fs::exists(file)) continue;
    ++files;
    std::ifstream in(file);
    const auto tolerance = nlohmann::json::parse(in).at("grading").at("tolerance");
    for (const auto& [field, value] : builtIn())
      EXPECT_EQ(tolerance.value(field, value), value) << file << ": " << field;
  }
  EXPECT_GT(files, 0);
}

TEST(GradingPolicy, BuiltInDefaultsEqualTheDocumentedOnes) {
  std::ifstream in(kRoot / "docs/grading.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  for (const auto& [field, value] : builtIn()) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(doc, m, std::regex("\\| `" + field + "` \\| ([0-9.]+) \\|"))) << field;
    EXPECT_EQ(std::stod(m[1].str()), value) << "docs/grading.md: " << field;
  }
}

}  // namespace

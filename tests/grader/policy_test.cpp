// The grading defaults are one set of numbers: the built-in Tolerance (what
// `shadelab compare` uses without --scene), every exercise's grading.json and
// the table in docs/grading.md must say the same. They once drifted: 0.05
// built in against 0.01 everywhere else scored the same pair 0.82 and 0.095.
#include "shadelab/grader/tolerance.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = SHADELAB_SOURCE_ROOT;

std::map<std::string, double> builtIn() {
  const shadelab::grader::Tolerance t;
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

// The table in docs/grading.md: field -> default.
std::map<std::string, double> documented() {
  std::ifstream in(kRoot / "docs/grading.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::map<std::string, double> out;
  for (const auto& [field, value] : builtIn()) {
    std::smatch m;
    if (std::regex_search(doc, m, std::regex("\\| `" + field + "` \\| ([0-9.]+) \\|"))) out[field] = std::stod(m[1].str());
  }
  return out;
}

TEST(GradingPolicy, BuiltInDefaultsEqualTheDocumentedOnes) {
  const auto doc = documented();
  for (const auto& [field, value] : builtIn()) {
    ASSERT_TRUE(doc.count(field)) << "docs/grading.md has no row for " << field;
    EXPECT_EQ(doc.at(field), value) << "docs/grading.md: " << field;
  }
}

// What `shadelab compare A B` (no --scene) says it used is the documented table.
TEST(GradingPolicy, CompareWithoutASceneUsesTheDocumentedDefaults) {
  const fs::path image = kRoot / "exercises/01_color/refs/parallelogram.png";
  const fs::path json = fs::temp_directory_path() / ("shadelab_policy_compare_" + std::to_string(::getpid()) + ".json");
  const std::string command = (fs::path(SHADELAB_BUILD_DIR) / "shadelab").string() + " compare " + image.string() +
                              " " + image.string() + " --json " + json.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(json);
  const auto record = nlohmann::json::parse(in);
  fs::remove(json);
  const auto doc = documented();
  ASSERT_EQ(doc.size(), builtIn().size());
  for (const auto& [field, value] : doc) EXPECT_EQ(record.at("tolerance").at(field).get<double>(), value) << field;
  EXPECT_EQ(record.at("max_points"), 1);
}

}  // namespace

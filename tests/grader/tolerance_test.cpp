// Reading grading policy (shadelab/grader/tolerance.h): a scene's "grading",
// which the framework keeps as written, and each exercise's grading.json, with
// errors located in the file they come from.
#include "shadelab/grader/tolerance.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>

namespace shadelab::grader {
namespace {

namespace fs = std::filesystem;

class GradingPolicyReader : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    root_ = fs::temp_directory_path() / ("shadelab_tolerance_test_" + std::to_string(random()));
    fs::create_directories(root_ / "exercises/01_color/scenes");
    fs::create_directories(root_ / "solutions/01_color/scenes");
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(root_, error);
  }
  fs::path write(const fs::path& relative, const std::string& text) const {
    std::ofstream(root_ / relative, std::ios::binary) << text;
    return root_ / relative;
  }
  Grading gradingOf(const std::string& scene_text) const {
    return sceneGrading(loadScene(write("exercises/01_color/scenes/scene.json", scene_text)));
  }
  // The scene loads (the framework does not read "grading"), and the grader
  // refuses its grading at line:column with a message mentioning each of `mentions`.
  void expectError(const std::string& scene_text, int line, int column,
                   std::initializer_list<std::string> mentions) const {
    const Scene scene = loadScene(write("exercises/01_color/scenes/scene.json", scene_text));
    try {
      sceneGrading(scene);
      ADD_FAILURE() << "expected a SceneError for " << scene_text;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), scene.file);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      for (const std::string& m : mentions) EXPECT_NE(std::string(e.what()).find(m), std::string::npos) << e.what();
    }
  }
  fs::path root_;
};

TEST_F(GradingPolicyReader, WithoutAnyFileTheBuiltInValuesApply) {
  const Grading g = gradingOf("{}");
  EXPECT_EQ(g.points, 1);
  EXPECT_EQ(g.tolerance.channel_threshold, Tolerance{}.channel_threshold);
  EXPECT_EQ(g.tolerance.zero_credit_fraction, Tolerance{}.zero_credit_fraction);
}

TEST_F(GradingPolicyReader, ParsesPointsAndTolerance) {
  const Grading g = gradingOf(R"({"grading": {"points": 2.5, "tolerance": {"channel_threshold": 3,
      "position_tolerance": 0, "max_failing_fraction": 0.01, "max_rmse": 4, "zero_credit_fraction": 0.2,
      "why": "w"}}})");
  EXPECT_EQ(g.points, 2.5);
  EXPECT_EQ(g.tolerance.channel_threshold, 3);
  EXPECT_EQ(g.tolerance.position_tolerance, 0);
  EXPECT_EQ(g.tolerance.max_failing_fraction, 0.01);
  EXPECT_EQ(g.tolerance.max_rmse, 4);
  EXPECT_EQ(g.tolerance.zero_credit_fraction, 0.2);
  EXPECT_EQ(g.tolerance.why, "w");
}

TEST_F(GradingPolicyReader, RejectsBadGradingWhereItIsWritten) {
  expectError(R"({"grading": {"points": 0}})", 1, 24, {"grading.points", "> 0"});
  expectError(R"({"grading": 3})", 1, 13, {"grading must be an object"});
  expectError(R"({"grading": {"tolerance": {"channel_threshold": 256}}})", 1, 49,
              {"channel_threshold", "[0, 255]"});
  expectError(R"({"grading": {"tolerance": {"max_failing_fraction": 1.5}}})", 1, 52,
              {"max_failing_fraction", "[0, 1]"});
  expectError(R"({"grading": {"tolerance": {"threshold": 2}}})", 1, 28,
              {"unknown key \"threshold\"", "grading.tolerance"});
  expectError(R"({"grading": {"tolerance": {"position_tolerance": 5}}})", 1, 50, {"position_tolerance", "[0, 4]"});
  expectError(R"({"grading": {"tolerance": {"max_rmse": 0}}})", 1, 40, {"max_rmse", "(0, 255]"});
  expectError(R"({"grading": {"tolerance": {"max_failing_fraction": 0.2}}})", 1, 27,
              {"zero_credit_fraction", "at least max_failing_fraction"});
  expectError(R"({"grading": {"tolerance": {"why": 3}}})", 1, 35, {"grading.tolerance.why"});
}

// "tests" names the tasks a scene grades, as declared (EX2.7 shade); the rest
// of what it calls is "also calls".
TEST_F(GradingPolicyReader, TestsNameDeclaredTasks) {
  const Grading g = gradingOf(R"({"grading": {"tests": ["EX2.7 shade", "EX2.5 distanceAttenuation"]}})");
  EXPECT_EQ(g.tests, (std::vector<std::string>{"EX2.7 shade", "EX2.5 distanceAttenuation"}));
  EXPECT_TRUE(gradingOf("{}").tests.empty());
  expectError(R"({"grading": {"tests": ["EX2.7 shdae"]}})", 1, 24,
              {"unknown task", "did you mean \"EX2.7 shade\"", "\"EX2.1 reflect\""});
  expectError(R"({"grading": {"tests": ["EX2.7"]}})", 1, 24, {"did you mean \"EX2.7 shade\""});
  expectError(R"({"grading": {"tests": ["EX2.7 shade", "EX2.7 shade"]}})", 1, 39, {"listed twice"});
  expectError(R"({"grading": {"tests": []}})", 1, 23, {"empty"});
  expectError(R"({"grading": {"tests": "EX2.7 shade"}})", 1, 23, {"grading.tests", "array"});
}

TEST(CallRoles, SplitsTheCallsIntoTestedAndAlsoCalled) {
  Grading g;
  const std::vector<std::string> calls{"EX2.2 lambert", "EX2.7 shade", "EX2.10 normalMatrix"};
  EXPECT_EQ(callRoles(g, calls).tests, calls);  // not stated: everything it calls is tested
  EXPECT_TRUE(callRoles(g, calls).also_calls.empty());
  g.tests = {"EX2.10 normalMatrix"};
  const CallRoles roles = callRoles(g, calls);
  EXPECT_EQ(roles.tests, g.tests);
  EXPECT_EQ(roles.also_calls, (std::vector<std::string>{"EX2.2 lambert", "EX2.7 shade"}));
}

// Public or held-out is the scene's folder (exercises/ or solutions/), so the
// key that once said it is an unknown key like any other.
TEST_F(GradingPolicyReader, VisibilityIsAnUnknownKey) {
  expectError(R"({"grading": {"visibility": "hidden"}})", 1, 14,
              {"unknown key \"visibility\" in grading", "\"points\", \"tolerance\""});
}

// exercises/NN_name/grading.json holds an exercise's defaults; held-out scenes
// in solutions/NN_name/scenes/ take the same file; a scene overrides field by field.
TEST_F(GradingPolicyReader, DefaultsComeFromTheExercisesFileAndScenesOverrideThem) {
  write("exercises/01_color/grading.json",
        R"({"about": "x", "grading": {"points": 3, "tolerance": {"channel_threshold": 4, "max_rmse": 5}}})");
  const Grading a = sceneGrading(loadScene(
      write("exercises/01_color/scenes/a.json", R"({"grading": {"tolerance": {"max_rmse": 6, "why": "w"}}})")));
  EXPECT_EQ(a.points, 3);
  EXPECT_EQ(a.tolerance.channel_threshold, 4);
  EXPECT_EQ(a.tolerance.max_rmse, 6);
  EXPECT_EQ(a.tolerance.why, "w");
  const Grading b = sceneGrading(loadScene(write("solutions/01_color/scenes/b.json", "{}")));
  EXPECT_EQ(b.tolerance.channel_threshold, 4) << "held-out scenes use the exercise's defaults too";
  EXPECT_EQ(b.tolerance.max_rmse, 5);
}

TEST_F(GradingPolicyReader, BadDefaultsFileIsALocatedError) {
  const fs::path file = write("exercises/01_color/grading.json", "{\"grading\": {\"visibility\": \"hidden\"}}");
  try {
    loadGradingDefaults(file);
    ADD_FAILURE() << "a defaults file cannot set visibility";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("grading.json:1:14:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("visibility"), std::string::npos) << e.what();
  }
}

TEST_F(GradingPolicyReader, DefaultsFilesHaveTheSceneFilesBounds) {
  const fs::path file = write("exercises/01_color/grading.json",
                              "{\"tolerance\": " + std::string(65, '[') + std::string(65, ']') + "}");
  try {
    loadGradingDefaults(file);
    FAIL() << "a grading.json nested 66 deep was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 78);
    EXPECT_NE(std::string(e.what()).find("nesting deeper than 64"), std::string::npos) << e.what();
  }
}

TEST(GradingPolicyRepository, EveryExerciseHasDefaultsThatLoadAndEverySceneAGrading) {
  const fs::path root = SHADELAB_SOURCE_ROOT;
  for (const auto& dir : fs::directory_iterator(root / "exercises")) {
    if (!dir.is_directory()) continue;
    const fs::path file = dir.path() / "grading.json";
    ASSERT_TRUE(fs::exists(file)) << file;
    const Grading g = loadGradingDefaults(file);
    EXPECT_GT(g.points, 0) << file;
    EXPECT_GT(g.tolerance.max_rmse, 0) << file;
  }
  int scenes = 0;
  for (const char* tree : {"exercises", "solutions"}) {
    if (!fs::is_directory(root / tree)) continue;  // a student kit has no solutions/
    for (const auto& entry : fs::recursive_directory_iterator(root / tree)) {
      if (entry.path().extension() != ".json" || entry.path().parent_path().filename() != "scenes") continue;
      Grading grading;
      EXPECT_NO_THROW(grading = sceneGrading(loadScene(entry.path()))) << entry.path();
      EXPECT_FALSE(grading.tests.empty()) << entry.path() << ": its \"grading\" says which tasks it \"tests\"";
      ++scenes;
    }
  }
  EXPECT_GT(scenes, fs::is_directory(root / "solutions") ? 100 : 50);
}

}  // namespace
}  // namespace shadelab::grader

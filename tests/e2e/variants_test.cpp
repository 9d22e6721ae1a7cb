// Legitimate variants (docs/grading.md, "Envelopes"): correct code written
// differently from the solutions scores full marks on every scene, public and
// held-out. Each module (solutions/test_modules/variant_*.cpp) says in its
// header what it varies and why that is legitimate.
#include "cli_support.h"

#include <string>

using namespace e2e;

namespace {

// Grades `module` on every scene and requires each to pass (or warn) and the
// total to be full marks.
void expectFullMarks(const std::string& module) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir(module);
  const CommandResult run = runShadelab("grade --impl " + moduleFile(module).string() +
                                        " --held-out --timeout 20 --json " + (dir / "results.json").string());
  ASSERT_NE(run.exit_code, 2) << run.output;
  const auto results = readJson(dir / "results.json");
  ASSERT_GT(results["scenes"].size(), 100u);
  for (const auto& scene : results["scenes"])
    EXPECT_TRUE(scene["status"] == "pass" || scene["status"] == "warn")
        << module << ": " << scene["id"] << ": " << scene["status"] << ": " << scene["message"];
  EXPECT_EQ(results["points"], results["max_points"]) << module << "\n" << run.output;
  fs::remove_all(dir);
}

}  // namespace

TEST(Variants, ExerciseTwoRewrittenWithGlmAndReciprocalsScoresFullMarks) { expectFullMarks("variant_lighting"); }

TEST(Variants, ExerciseTwoInDoublePrecisionScoresFullMarks) { expectFullMarks("variant_double"); }

TEST(Variants, ExerciseTwoWithFusedMultiplyAddsScoresFullMarks) { expectFullMarks("variant_fma"); }

TEST(Variants, ExerciseTwoAlongOtherVectorsAndSumOrdersScoresFullMarks) { expectFullMarks("variant_vectors"); }

TEST(Variants, ExerciseOneRewrittenScoresFullMarks) { expectFullMarks("variant_color"); }

TEST(Variants, ExerciseThreeRewrittenScoresFullMarks) { expectFullMarks("variant_texture"); }

TEST(Variants, ExerciseFourAsMesaComputesItScoresFullMarks) { expectFullMarks("variant_fog"); }

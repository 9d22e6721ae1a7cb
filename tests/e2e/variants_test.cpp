// Legitimate variants (docs/grading.md, "Envelopes"): correct code written
// differently from the solutions scores full marks on every scene, public and
// held-out.
#include "cli_support.h"

using namespace e2e;

TEST(Variants, ExerciseTwoRewrittenWithGlmAndReciprocalsScoresFullMarks) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("variants");
  const CommandResult run = runShadelab("grade --impl " + moduleFile("variant_lighting").string() +
                                        " --held-out --timeout 20 --json " + (dir / "results.json").string());
  ASSERT_NE(run.exit_code, 2) << run.output;
  const auto results = readJson(dir / "results.json");
  ASSERT_GT(results["scenes"].size(), 100u);
  for (const auto& scene : results["scenes"])
    EXPECT_TRUE(scene["status"] == "pass" || scene["status"] == "warn")
        << scene["id"] << ": " << scene["status"] << ": " << scene["message"];
  EXPECT_EQ(results["points"], results["max_points"]) << run.output;
  fs::remove_all(dir);
}

// The term breakdown of a failing lit scene (grader/src/compare/terms.cpp):
// a specular that overflows to Inf stays in the specular term; the other
// terms' renders still match (Inf times a zero coefficient would be NaN).
#include "cli_support.h"

using namespace e2e;

TEST(Terms, AnOverflowingSpecularIsBlamedOnTheSpecularTermAlone) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit): its fixture holds a correct shade()";
  const fs::path dir = tempDir("terms");
  const CommandResult run =
      runShadelab("grade --impl " + moduleFile("specular_overflow").string() +
                  " --scenes 02_lighting/shininess_128_phong 02_lighting/shininess_sweep_gouraud --json " +
                  (dir / "results.json").string());
  ASSERT_NE(run.exit_code, 2) << run.output;
  const auto scenes = readJson(dir / "results.json")["scenes"];
  ASSERT_EQ(scenes.size(), 2u) << run.output;
  for (const auto& scene : scenes) {
    SCOPED_TRACE(scene["id"].get<std::string>());
    EXPECT_EQ(scene["status"], "fail");
    ASSERT_EQ(scene["terms"].size(), 4u) << scene.dump();
    for (const auto& t : scene["terms"])
      EXPECT_EQ(t["matches"], t["term"] != "specular") << t.dump();
    EXPECT_EQ(scene["term_summary"], "wrong term: specular; right: emission, ambient, diffuse") << scene.dump();
  }
  fs::remove_all(dir);
}

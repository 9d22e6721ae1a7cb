// A scene calls only what it needs (docs/architecture.md, "What a scene
// calls"): with only shade() (EX2.7) written, every scene whose "tests" name
// shade() grades, because the framework supplies the normal matrix of a rigid
// or uniformly scaled modelview itself.
#include "cli_support.h"

#include <algorithm>

using namespace e2e;

namespace {

bool has(const nlohmann::json& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

}  // namespace

TEST(Needs, OnlyShadeWrittenGradesEverySceneThatTestsShade) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("needs");
  const CommandResult run = runShadelab("grade --impl " + moduleFile("shade_only").string() +
                                        " --held-out --timeout 10 --json " + (dir / "shade_only.json").string());
  ASSERT_NE(run.exit_code, 2) << run.output;
  int about_shade = 0, needing_more = 0;
  const nlohmann::json results = readJson(dir / "shade_only.json");
  for (const auto& scene : results["scenes"]) {
    const std::string id = scene["id"], message = scene["message"];
    // Tasks a scene may test beside shade(), which shade_only leaves as stubs.
    std::string stub_tested;
    for (const char* task : {"EX2.10 normalMatrix", "EX2.16 colorMaterial"})
      if (has(scene["tests"], task)) stub_tested = task;
    if (!stub_tested.empty()) {
      ++needing_more;
      EXPECT_NE(message.find(stub_tested + " is not implemented"), std::string::npos)
          << id << " tests " << stub_tested << ", so the stub's must stop it: " << message;
    } else if (has(scene["tests"], "EX2.7 shade")) {
      ++about_shade;
      EXPECT_EQ(scene["status"], "pass") << id << " tests shade(): " << message;
    }
    // A stub the scene needs but does not test: the message says what it tests.
    for (const auto& also : scene["also_calls"])
      if (scene["status"] == "not implemented" && message.starts_with(also.get<std::string>() + " "))
        EXPECT_NE(message.find("this scene tests"), std::string::npos) << id << ": " << message;
  }
  // 0 of them graded while every lit scene asked the student for the normal matrix.
  EXPECT_GE(about_shade, 40) << "fewer scenes test shade() than the repository has";
  EXPECT_GE(needing_more, 2) << "no scene tests the normal matrix (an unevenly scaled object) or colour material";
  fs::remove_all(dir);
}

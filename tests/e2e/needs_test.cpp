// A scene calls only what it needs (docs/architecture.md, "What a scene
// calls"): with only shade() (EX2.7) written, every lit scene whose reference
// calls nothing but shade() and its helpers grades, because the framework
// supplies the normal matrix of a rigid modelview itself.
#include "cli_support.h"

#include <regex>
#include <set>

using namespace e2e;

namespace {

// "EX2.7 shade" -> 7 for exercise 2; -1 for any other exercise.
int ex02Task(const std::string& function) {
  std::smatch m;
  static const std::regex tag(R"(EX2\.(\d+) .*)");
  return std::regex_match(function, m, tag) ? std::stoi(m[1]) : -1;
}

}  // namespace

TEST(Needs, OnlyShadeWrittenGradesEveryScenePurelyAboutShade) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("needs");
  const CommandResult ref = runShadelab("grade --impl solutions --held-out --scenes '02_lighting/*' --json " +
                                        (dir / "solutions.json").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const CommandResult run = runShadelab("grade --impl " + moduleFile("shade_only").string() +
                                        " --held-out --scenes '02_lighting/*' --timeout 10 --json " +
                                        (dir / "shade_only.json").string());
  ASSERT_NE(run.exit_code, 2) << run.output;
  const auto solutions = readJson(dir / "solutions.json")["scenes"];
  const auto graded = readJson(dir / "shade_only.json")["scenes"];
  ASSERT_EQ(solutions.size(), graded.size());
  int about_shade = 0, needing_more = 0;
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    const std::string id = solutions[i]["id"];
    ASSERT_EQ(graded[i]["id"], id);
    bool only_shade = true, calls_normal_matrix = false;
    for (const auto& f : solutions[i]["functions"]) {
      const int task = ex02Task(f.get<std::string>());
      only_shade = only_shade && task >= 1 && task <= 7;  // shade and what shade itself calls
      calls_normal_matrix = calls_normal_matrix || task == 10;
    }
    if (only_shade) {
      ++about_shade;
      EXPECT_EQ(graded[i]["status"], "pass") << id << ": " << graded[i]["message"];
    } else if (calls_normal_matrix) {
      ++needing_more;
      EXPECT_NE(graded[i]["message"].get<std::string>().find("EX2.10 normalMatrix"), std::string::npos)
          << id << " calls the normal matrix, so the stub's must stop it: " << graded[i]["message"];
    }
  }
  // 0 of them graded while every lit scene asked the student for the normal matrix.
  EXPECT_GE(about_shade, 20) << "fewer scenes about shade() alone than the repository has";
  EXPECT_GE(needing_more, 1) << "no scene tests the normal matrix (a scaled object)";
  fs::remove_all(dir);
}

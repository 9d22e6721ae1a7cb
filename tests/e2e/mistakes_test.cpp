// A reference solution with one deliberate bug (solutions/mistakes.h) must fail
// the scenes that bug affects and pass every other one.
#include "cli_support.h"
#include "shadelab/scene.h"

#include <functional>
#include <set>

using namespace e2e;

namespace {

struct Graded {
  std::set<std::string> failing, passing;
  std::map<std::string, shadelab::Scene> scenes;
};

Graded gradeMistake(const std::string& mistake) {
  const fs::path json = tempDir(mistake) / "grade.json";
  const CommandResult run = runShadelab("grade --held-out --impl " + moduleFile("shadelab_mistake_" + mistake).string() +
                                        " --json " + json.string());
  Graded g;
  EXPECT_EQ(run.exit_code, 1) << mistake << " must fail something:\n" << run.output;
  const nlohmann::json report = readJson(json);
  for (const auto& s : report["scenes"]) {
    const std::string id = s["id"];
    (s["status"] == "pass" ? g.passing : g.failing).insert(id);
    EXPECT_TRUE(s["status"] == "pass" || s["status"] == "fail") << id << ": " << s["status"] << " " << s["message"];
    g.scenes.emplace(id, shadelab::loadScene(s["file"].get<std::string>()));
  }
  return g;
}

// Every failing scene must be one the bug can affect, and at least one must fail.
void expectFailsExactlyWhere(const std::string& mistake, const std::function<bool(const shadelab::Scene&)>& affected) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Graded g = gradeMistake(mistake);
  EXPECT_FALSE(g.failing.empty()) << mistake << " fails no scene: no scene catches it";
  EXPECT_FALSE(g.passing.empty()) << mistake << " passes no scene";
  for (const auto& id : g.failing)
    EXPECT_TRUE(affected(g.scenes.at(id))) << mistake << " fails " << id << ", which it should not affect";
}

bool shadesInCpp(const shadelab::Scene& s) { return s.lighting && s.pipeline != shadelab::Pipeline::Gl; }

}  // namespace

TEST(Mistakes, NoNlGateFailsOnlyCppLitScenes) {
  expectFailsExactlyWhere("NoNlGate", shadesInCpp);
}

TEST(Mistakes, ReflectSignFlippedFailsOnlyPhongModelScenes) {
  expectFailsExactlyWhere("ReflectSignFlipped", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && s.specular_model == shadelab::ex02::SpecularModel::Phong;
  });
}

TEST(Mistakes, NormalMatrixNotInverseFailsOnlyNonUniformScales) {
  expectFailsExactlyWhere("NormalMatrixNotInverse", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && std::any_of(s.objects.begin(), s.objects.end(), [](const shadelab::Object& o) {
             const auto k = o.transform.scale;
             return k.x != k.y || k.y != k.z;
           });
  });
}

// The materials practical (EX2.18, docs/grading.md "Looks"): different good
// answers pass every look, public and held-out, without a hint; the wrong kind
// of material fails each look with a hint naming the lecture's rule it breaks;
// and the framework's own lighting is exactly what the GL track would draw.
#include "cli_support.h"

#include "shadelab/image.h"

#include <fstream>

using namespace e2e;

namespace {

const std::string kLookScenes = " --held-out --scenes '02_lighting/look*' '02_lighting/stiff_looks*' --timeout 20";

nlohmann::json gradeLooks(const std::string& module, const fs::path& dir) {
  const CommandResult run =
      runShadelab("grade --impl " + moduleFile(module).string() + kLookScenes + " --json " + (dir / "r.json").string());
  EXPECT_NE(run.exit_code, 2) << run.output;
  return readJson(dir / "r.json");
}

}  // namespace

// Three answers written independently of the targets (solutions/test_modules/
// variant_{lighting,double,fma}.cpp: other colours, proportions, shininess).
TEST(Looks, ThreeDifferentGoodAnswersPassEveryLookWithoutAHint) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  for (const char* module : {"variant_lighting", "variant_double", "variant_fma"}) {
    const fs::path dir = tempDir(std::string("looks-") + module);
    const nlohmann::json results = gradeLooks(module, dir);
    ASSERT_EQ(results["scenes"].size(), 7u) << module << ": five public looks, the held-out line-up and the stiff coarse one";
    for (const auto& scene : results["scenes"]) {
      EXPECT_EQ(scene["status"], "pass") << module << ": " << scene["id"] << ": " << scene["message"]
                                         << " " << scene["metrics"]["reason"];
      EXPECT_TRUE(scene["hints"].empty()) << module << ": " << scene["id"] << ": " << scene["hints"];
    }
  }
}

TEST(Looks, TheWrongKindOfMaterialFailsEveryLookWithAHint) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const nlohmann::json results = gradeLooks("looks_swapped", tempDir("looks-swapped"));
  // What each swapped look's hints must say (solutions/test_modules/looks_swapped.cpp).
  const std::map<std::string, std::string> expected_hint = {
      {"02_lighting/look_gold_gl", "gold: specular (1, 1, 1) is greyer than the metal"},
      {"02_lighting/look_silver_gl", "silver: specular (0.25, 0.25, 0.25) is no larger than diffuse"},
      {"02_lighting/look_red_plastic_gl", "red_plastic: specular (0.55, 0.05, 0.04) is coloured"},
      {"02_lighting/look_white_plastic_gl", "white_plastic: specular is 0"},
      {"02_lighting/look_clay_gl", "clay: specular (0.35, 0.35, 0.35); clay has no highlight"}};
  ASSERT_EQ(results["scenes"].size(), 7u);
  for (const auto& scene : results["scenes"]) {
    const std::string id = scene["id"];
    EXPECT_EQ(scene["status"], "fail") << id << ": " << scene["metrics"]["reason"];
    EXPECT_LE(scene["points"].get<double>(), scene["max_points"].get<double>() / 3) << id << ": the wrong kind of material";
    const std::string hints = scene["hints"].dump();
    if (const auto it = expected_hint.find(id); it != expected_hint.end())
      EXPECT_NE(hints.find(it->second), std::string::npos) << id << " should hint \"" << it->second << "\": " << hints;
    else  // the line-ups hold all five
      EXPECT_EQ(scene["hints"].size(), 8u) << id << ": " << hints;
  }
}

// A material outside EX2.18's contract is the student's error, named, on its
// own look's scene: GL would refuse shininess 200 and read a NaN as anything.
TEST(Looks, AMaterialOutsideTheContractIsAnErrorNamingTheLookAndTheValue) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const nlohmann::json results = gradeLooks("looks_out_of_range", tempDir("looks-out-of-range"));
  const std::map<std::string, std::string> expected = {
      {"02_lighting/look_gold_gl", "for gold a material whose diffuse component 1 is nan"},
      {"02_lighting/look_silver_gl", "for silver a material whose shininess is 200"},
      {"02_lighting/look_red_plastic_gl", "for red_plastic a material whose specular component 0 is 1.5"},
      {"02_lighting/look_white_plastic_gl", "for white_plastic a material whose ambient component 0 is -0.1"},
      {"02_lighting/look_clay_gl", "for clay a material whose emission component 2 is inf"}};
  ASSERT_EQ(results["scenes"].size(), 7u);
  for (const auto& scene : results["scenes"]) {
    const std::string id = scene["id"], message = scene["message"];
    EXPECT_EQ(scene["status"], "error") << id << ": " << message;
    EXPECT_EQ(scene["points"], 0) << id;
    EXPECT_NE(message.find("EX2.18 lookMaterial returned"), std::string::npos) << id << ": " << message;
    if (const auto it = expected.find(id); it != expected.end())
      EXPECT_NE(message.find(it->second), std::string::npos) << id << ": " << message;
  }
}

// The look scenes are lit by the framework's calls (framework/src/
// framework_lighting.cpp), not the student's EX2.11-EX2.15: given the same
// material, they must draw exactly what the solutions' GL track draws.
TEST(Looks, TheFrameworksLightingIsTheGlTracksBitForBit) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("looks-lighting");
  const fs::path scene = fs::path(SHADELAB_SOURCE_ROOT) / "exercises/02_lighting/scenes/look_gold_gl.json";
  ASSERT_EQ(runShadelab("render " + scene.string() + " --impl " + moduleFile("looks_swapped").string() + " -o " +
                        (dir / "look.png").string())
                .exit_code,
            0);
  // The same scene with looks_swapped's gold (the lecture's example material) written out.
  std::ifstream in(scene);
  nlohmann::json copy = nlohmann::json::parse(in);
  for (auto& object : copy["objects"]) {
    object.erase("look");
    object["material"] = {{"ambient", {0.2, 0.2, 0.2}}, {"diffuse", {1.0, 0.8, 0.0}}, {"specular", {1, 1, 1}},
                          {"emission", {0.0, 0.8, 0.2}}, {"shininess", 100}};
  }
  copy.erase("grading");
  std::ofstream(dir / "material_gl.json") << copy.dump(2);
  const CommandResult gl = runShadelab("render " + (dir / "material_gl.json").string() + " --impl solutions -o " +
                                       (dir / "gl.png").string());
  ASSERT_EQ(gl.exit_code, 0) << gl.output;
  const shadelab::Image a = shadelab::readImage(dir / "look.png"), b = shadelab::readImage(dir / "gl.png");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(a.pixels == b.pixels) << "the framework's lighting differs from the solutions' GL track";
}

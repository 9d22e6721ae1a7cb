// The Mesa oracle for exercise 02 (docs/architecture.md §4): for every lit scene, the
// solutions' per-vertex shade() (gouraud pipeline) must match Mesa's own
// fixed-function lighting of the same scene (the gl pipeline, through the
// solutions' glLight/glMaterial calls) within 1/255 per channel.
// On stiff scenes (docs/grading.md, "Envelopes") the scene's stored envelope
// is allowed on top: there the reference itself moves under a few ulps.
//
// Excluded, each for a stated reason (docs/gl-numerics.md §2.3, §5, §6):
//  - specular_model "phong": GL has no r.v term, so there is no Mesa twin;
//  - looks (EX2.18): no shade() to check; the framework lights them with
//    Mesa's own lighting, which e2e/looks_test.cpp compares with the GL track;
//  - shininess exactly 0 with an attenuated or spot light: Mesa computes
//    (n.l)^(n.l) for the specular factor where GL 2.1 says 1;
//  - NaN cases (a light at a vertex, k0 = k1 = k2 = 0) are rejected or avoided
//    by the scenes themselves. Spot-cone boundaries (Mesa's strict ">") are kept
//    1e-4 away from any vertex by the scene authors.
#include "oracle_support.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

bool attenuatedOrSpot(const Light& l) {
  const bool attenuated = l.constant_attenuation != 1 || l.linear_attenuation != 0 || l.quadratic_attenuation != 0;
  return l.position.w != 0 && (attenuated || l.spot_cutoff != 180);
}

bool hasMesaTwin(const Scene& s) {
  if (!s.lighting || s.specular_model != ex02::SpecularModel::Blinn) return false;
  if (usesLooks(s)) return false;  // lit by the framework's GL calls alone (e2e/looks_test.cpp)
  const bool zero_shininess = std::any_of(s.objects.begin(), s.objects.end(),
                                          [](const Object& o) { return o.material.shininess == 0; });
  return !(zero_shininess && std::any_of(s.lights.begin(), s.lights.end(), attenuatedOrSpot));
}

}  // namespace

class Ex02Oracle : public testing::TestWithParam<oracle::fs::path> {};

TEST_P(Ex02Oracle, PerVertexShadeMatchesMesaWithinOneLevel) {
  Scene gouraud = loadScene(GetParam());
  gouraud.pipeline = Pipeline::Gouraud;
  Scene gl = gouraud;
  gl.pipeline = Pipeline::Gl;

  const RenderResult mine = renderScene(gouraud, oracle::solutions());
  const RenderResult mesa = renderScene(gl, oracle::solutions());
  const auto d = oracle::difference(mine.image, mesa.image, gouraud.background, oracle::envelopeOf(GetParam()));
  EXPECT_LE(d.max, 1) << gouraud.id() << ": shade() per vertex and Mesa differ by " << d.max << "/255 at (" << d.x
                      << ", " << d.y << ") channel " << d.channel;
  EXPECT_GT(d.covered, 100u) << gouraud.id() << ": the scene must actually draw something";
  std::printf("oracle %s: max difference %d/255\n", gouraud.id().c_str(), d.max);
}

// One line with the totals, for `ctest -L oracle -V`.
TEST(Ex02OracleSummary, CountsScenesAndTheLargestDifference) {
  if (!oracle::fs::exists(oracle::solutionsModule())) GTEST_SKIP() << "no solutions/ (student kit)";
  int worst = 0;
  const auto scenes = oracle::scenesOf("02_lighting", hasMesaTwin);
  for (const auto& file : scenes) {
    Scene gouraud = loadScene(file);
    gouraud.pipeline = Pipeline::Gouraud;
    Scene gl = gouraud;
    gl.pipeline = Pipeline::Gl;
    worst = std::max(worst, oracle::difference(renderScene(gouraud, oracle::solutions()).image,
                                               renderScene(gl, oracle::solutions()).image, gouraud.background,
                                               oracle::envelopeOf(file))
                                .max);
  }
  std::printf("exercise-02 oracle: %zu scenes, largest difference %d/255\n", scenes.size(), worst);
  EXPECT_GE(scenes.size(), 5u) << "the oracle must cover a real share of the lighting scenes";
  EXPECT_LE(worst, 1);
}

INSTANTIATE_TEST_SUITE_P(AllLitScenes, Ex02Oracle,
                         testing::ValuesIn(oracle::fs::exists(oracle::solutionsModule())
                                               ? oracle::scenesOf("02_lighting", hasMesaTwin)
                                               : std::vector<oracle::fs::path>{}),
                         [](const testing::TestParamInfo<oracle::fs::path>& p) { return oracle::testName(p.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Ex02Oracle);

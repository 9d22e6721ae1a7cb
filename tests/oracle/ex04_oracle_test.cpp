// The Mesa oracle for exercise 04 (docs/gl-numerics.md §7): every fog scene,
// fogged per pixel by the solutions' C++ (phong pipeline), must match Mesa's
// own fog of the same scene through the solutions' setFog (gl pipeline) within
// 1/255 per channel. llvmpipe computes the fog factor per fragment from the
// interpolated |z_e|, exactly what the per-pixel pipeline does.
//
// Per-vertex fog (gouraud) is a different method that GL 2.1 also allows: it
// is not held to Mesa's per-pixel result, but measured against it, with two
// checks: on the scenes' fine meshes it stays within the bound below, and on
// one coarse quad it differs plainly (so Mesa is indeed per pixel, and the
// per-vertex scenes test something the per-pixel ones do not).
#include "oracle_support.h"
#include "shadelab/meshes.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {

bool fogged(const Scene& s) { return s.fog.has_value() && !s.lighting; }

// Measured on the fog scenes (8 x 16 ground plane): at most 3/255, where a
// triangle's vertices straddle the clamp at f = 0 (linear fog beyond
// GL_FOG_END) or exp2's curve bends within a triangle (dense fog).
constexpr int kPerVertexBound = 4;

}  // namespace

class Ex04Oracle : public testing::TestWithParam<oracle::fs::path> {};

TEST_P(Ex04Oracle, PerPixelFogMatchesMesaWithinOneLevel) {
  Scene phong = loadScene(GetParam());
  phong.pipeline = Pipeline::Phong;
  Scene gl = phong;
  gl.pipeline = Pipeline::Gl;
  const RenderResult mine = renderScene(phong, oracle::solutions());
  const RenderResult mesa = renderScene(gl, oracle::solutions());
  const auto d = oracle::difference(mine.image, mesa.image, phong.background, oracle::envelopeOf(GetParam()));
  EXPECT_LE(d.max, 1) << phong.id() << ": per-pixel fog and Mesa's differ by " << d.max << "/255 at (" << d.x << ", "
                      << d.y << ") channel " << d.channel;
  EXPECT_GT(d.covered, 100u) << phong.id() << ": the scene must actually draw something";
  std::printf("oracle %s: per pixel, max difference %d/255\n", phong.id().c_str(), d.max);
}

TEST_P(Ex04Oracle, PerVertexFogStaysNearMesasPerPixelFog) {
  Scene gouraud = loadScene(GetParam());
  // end == start: the factor steps from 0 to 1 within one unit of depth,
  // inside single triangles, which per-vertex fog cannot follow (measured 50/255).
  if (gouraud.fog->mode == ex04::FogMode::Linear && gouraud.fog->start == gouraud.fog->end)
    GTEST_SKIP() << "a step fog has no per-vertex twin";
  gouraud.pipeline = Pipeline::Gouraud;
  Scene gl = gouraud;
  gl.pipeline = Pipeline::Gl;
  const auto d = oracle::difference(renderScene(gouraud, oracle::solutions()).image,
                                    renderScene(gl, oracle::solutions()).image, gouraud.background);
  EXPECT_LE(d.max, kPerVertexBound) << gouraud.id() << ": per-vertex fog and Mesa's differ by " << d.max
                                    << "/255 at (" << d.x << ", " << d.y << ")";
  std::printf("oracle %s: per vertex, max difference %d/255\n", gouraud.id().c_str(), d.max);
}

INSTANTIATE_TEST_SUITE_P(AllFogScenes, Ex04Oracle,
                         testing::ValuesIn(oracle::fs::exists(oracle::solutionsModule())
                                               ? oracle::scenesOf("04_fog", fogged)
                                               : std::vector<oracle::fs::path>{}),
                         [](const testing::TestParamInfo<oracle::fs::path>& p) { return oracle::testName(p.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Ex04Oracle);

// One quad of the ground plane, dense exp fog: per vertex only its corners are
// fogged exactly; Mesa, per pixel, matches the per-pixel pipeline instead.
TEST(Ex04OracleCoarse, MesaFogsPerPixelNotPerVertex) {
  if (!oracle::fs::exists(oracle::solutionsModule())) GTEST_SKIP() << "needs the solutions";
  Scene s = loadScene(oracle::fs::path(SHADELAB_SOURCE_ROOT) / "exercises/04_fog/scenes/fog_exp_phong.json");
  s.objects.resize(1);
  s.objects[0].mesh = meshes::plane(1, 1);
  s.fog->density = 0.2f;
  Scene gl = s, gouraud = s;
  gl.pipeline = Pipeline::Gl;
  gouraud.pipeline = Pipeline::Gouraud;
  const Image mesa = renderScene(gl, oracle::solutions()).image;
  EXPECT_LE(oracle::difference(renderScene(s, oracle::solutions()).image, mesa, s.background).max, 1);
  EXPECT_GE(oracle::difference(renderScene(gouraud, oracle::solutions()).image, mesa, s.background).max, 20)
      << "per-vertex fog on one quad should differ plainly from Mesa's per-pixel fog";
}

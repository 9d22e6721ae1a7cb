// The Mesa oracle for exercise 01: for every color scene that draws per-vertex
// colored meshes, the solutions' per-pixel (phong) render must match Mesa's own
// rasterization and interpolation of the same scene drawn with glColor/glVertex
// (the gl pipeline) within 1/255 per channel. This keeps the framework's G-buffer
// (coverage, quad split, perspective-correct weights) and the solutions honest
// against an implementation nobody here wrote. On stiff scenes the scene's stored
// envelope (docs/grading.md, "Envelopes") is allowed on top.
#include "oracle_support.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

using namespace shadelab;

namespace {
// The lecture's parallelogram is drawn by fixed code, so it has no per-pixel
// twin; points and lines have their own oracle (ex01_points_lines_oracle_test.cpp).
bool drawsColoredMeshes(const Scene& s) {
  return !usesPointsOrLines(s) && std::all_of(s.objects.begin(), s.objects.end(),
                                              [](const Object& o) { return o.draw != GlDraw::Parallelogram; });
}
}  // namespace

class Ex01Oracle : public testing::TestWithParam<oracle::fs::path> {};

TEST_P(Ex01Oracle, PerPixelMatchesMesaWithinOneLevel) {
  Scene phong = loadScene(GetParam());
  phong.pipeline = Pipeline::Phong;
  Scene gl = phong;
  gl.pipeline = Pipeline::Gl;
  for (Object& o : gl.objects) o.draw = GlDraw::ColoredMesh3f;

  const RenderResult mine = renderScene(phong, oracle::solutions());
  const RenderResult mesa = renderScene(gl, oracle::solutions());
  const auto d = oracle::difference(mine.image, mesa.image, phong.background, oracle::envelopeOf(GetParam()));
  EXPECT_LE(d.max, 1) << phong.id() << ": per-pixel and Mesa differ by " << d.max << "/255 at (" << d.x << ", " << d.y
                      << ") channel " << d.channel;
  EXPECT_GT(d.covered, 100u) << phong.id() << ": the scene must actually draw something";
  std::printf("oracle %s: max difference %d/255\n", phong.id().c_str(), d.max);
}

INSTANTIATE_TEST_SUITE_P(AllColorScenes, Ex01Oracle,
                         testing::ValuesIn(oracle::fs::exists(oracle::solutionsModule())
                                               ? oracle::scenesOf("01_color", drawsColoredMeshes)
                                               : std::vector<oracle::fs::path>{}),
                         [](const testing::TestParamInfo<oracle::fs::path>& p) { return oracle::testName(p.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Ex01Oracle);

// The Mesa oracle for exercise 03: for every unlit textured scene (and every
// cube-map background), the solutions' per-pixel sampler (phong pipeline) must
// match Mesa's own texturing of the same scene through the solutions' GL track
// (gl pipeline) within 1/255 per channel.
// On stiff scenes (docs/grading.md, "Envelopes") the scene's stored envelope
// is allowed on top: there the reference itself moves under a few ulps.
//
// llvmpipe samples RGBA8 textures with REPEAT/CLAMP_TO_EDGE on an 8-bit
// fixed-point path that is off by up to 1.3/255 from the exact formula
// (docs/gl-numerics.md §3.2); GALLIVM_PERF=no_aos_sampling selects its float path,
// which matches exactly, so it is set for this whole test binary (it changes
// nothing for the untextured exercise-01/02 oracles). Mesa reads it once, when
// the first context is created.
//
// Excluded, with the reason:
//  - lit scenes: GL lights per vertex, the phong pipeline per pixel;
//  - "texcoords": "lat_long": the per-pixel mapping has no per-vertex GL twin;
//  - mipmapped scenes whose level of detail is not an integer or half-integer
//    (llvmpipe's piecewise-linear log2 is low by up to 0.043 there, §3.2):
//    the scene authors keep those lit or list them in kInexactLod below.
#include "oracle_support.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

using namespace shadelab;

namespace {

const bool kFloatSampling = [] { return setenv("GALLIVM_PERF", "no_aos_sampling", 1) == 0; }();

// Scenes whose level of detail varies continuously (a plane to the horizon):
// GL and the exact formula pick mip levels differently by design.
const std::set<std::string> kInexactLod = {"horizon_mipmap_phong"};

bool hasMesaTwin(const Scene& s) {
  if (s.lighting || kInexactLod.count(s.name)) return false;
  bool textured = s.background_cube_map.has_value();
  for (const Object& o : s.objects) {
    if (o.texcoords_from == TexcoordSource::LatLong) return false;
    textured = textured || o.texture.has_value();
  }
  return textured;
}

}  // namespace

class Ex03Oracle : public testing::TestWithParam<oracle::fs::path> {};

TEST_P(Ex03Oracle, PerPixelSamplerMatchesMesaWithinOneLevel) {
  ASSERT_TRUE(kFloatSampling);
  Scene phong = loadScene(GetParam());
  phong.pipeline = Pipeline::Phong;
  Scene gl = phong;
  gl.pipeline = Pipeline::Gl;

  const RenderResult mine = renderScene(phong, oracle::solutions());
  const RenderResult mesa = renderScene(gl, oracle::solutions());
  const auto d = oracle::difference(mine.image, mesa.image, phong.background, oracle::envelopeOf(GetParam()));
  EXPECT_LE(d.max, 1) << phong.id() << ": the per-pixel sampler and Mesa differ by " << d.max << "/255 at (" << d.x
                      << ", " << d.y << ") channel " << d.channel;
  EXPECT_GT(d.covered, 100u) << phong.id() << ": the scene must actually draw something";
  std::printf("oracle %s: max difference %d/255\n", phong.id().c_str(), d.max);
}

INSTANTIATE_TEST_SUITE_P(AllTextureScenes, Ex03Oracle,
                         testing::ValuesIn(oracle::fs::exists(oracle::solutionsModule())
                                               ? oracle::scenesOf("03_texture", hasMesaTwin)
                                               : std::vector<oracle::fs::path>{}),
                         [](const testing::TestParamInfo<oracle::fs::path>& p) { return oracle::testName(p.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Ex03Oracle);

// The Mesa oracle for points and lines (docs/gl-numerics.md §8): the solutions'
// C++ track, through the framework's CPU rasteriser (the phong pipeline), must
// draw what Mesa draws with the solutions' glPointSize / glLineWidth /
// glLineStipple / glPolygonMode (the gl pipeline). Points exactly; lines up to
// where llvmpipe's ends depart from the diamond-exit rule, a few pixels per
// hundred lines, bounded here as measured.
#include "oracle_support.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace shadelab;

namespace {

// Pixels whose colors differ by more than 1/255 in some channel: the rounding
// of the color itself is not what this oracle is about, coverage is.
std::size_t differingPixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs |= std::abs(toUnorm8(a.pixels[i + c]) - toUnorm8(b.pixels[i + c])) > 1;
    n += differs;
  }
  return n;
}

struct Renders {
  Image phong, gl;
};
Renders renderBoth(Scene scene) {
  scene.pipeline = Pipeline::Phong;
  Renders r{renderScene(scene, oracle::solutions()).image, {}};
  scene.pipeline = Pipeline::Gl;
  r.gl = renderScene(scene, oracle::solutions()).image;
  return r;
}

bool onlyPoints(const Scene& s) {
  return std::all_of(s.objects.begin(), s.objects.end(), [](const Object& o) {
    return o.point_size || o.polygon_mode == ex01::PolygonMode::Point;
  });
}

}  // namespace

class Ex01PointsLinesOracle : public testing::TestWithParam<oracle::fs::path> {};

// Every points-and-lines scene: points pixel for pixel, lines within 1 % of
// the pixels Mesa covers (measured: at most 10 of 2176, 0.46 %, on lines_wide).
TEST_P(Ex01PointsLinesOracle, MatchesMesaPointsExactlyLinesButForTheirEnds) {
  const Scene scene = loadScene(GetParam());
  const Renders r = renderBoth(scene);
  const std::size_t covered = oracle::difference(r.phong, r.gl, scene.background).covered;
  const std::size_t differing = differingPixels(r.phong, r.gl);
  std::printf("oracle %s: %zu of %zu covered pixels differ\n", scene.id().c_str(), differing, covered);
  ASSERT_GT(covered, 100u) << scene.id() << ": the scene must actually draw something";
  if (onlyPoints(scene))
    EXPECT_EQ(differing, 0u) << scene.id() << ": a point's block is exact in GL and in Mesa";
  else
    EXPECT_LE(double(differing), 0.01 * double(covered)) << scene.id();
}

INSTANTIATE_TEST_SUITE_P(AllPointsAndLinesScenes, Ex01PointsLinesOracle,
                         testing::ValuesIn(oracle::fs::exists(oracle::solutionsModule())
                                               ? oracle::scenesOf("01_color", usesPointsOrLines)
                                               : std::vector<oracle::fs::path>{}),
                         [](const testing::TestParamInfo<oracle::fs::path>& p) { return oracle::testName(p.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Ex01PointsLinesOracle);

namespace {

// One object of random lines in a 64 x 64 window whose coordinates are pixels,
// their vertices in [lo, hi]^2 (beyond the window: clipped).
Scene randomLines(std::mt19937& rng, ex01::LineKind kind, float width, bool stippled, float lo = 4, float hi = 60) {
  Scene s;
  s.name = "random_lines";
  s.exercise = "01_color";
  s.width = s.height = 64;
  s.camera.left = 0, s.camera.right = 64, s.camera.bottom = 0, s.camera.top = 64;
  std::uniform_real_distribution<float> at(lo, hi);
  std::uniform_int_distribution<int> pattern(0, 0xFFFF), factor(1, 4);
  Object o;
  o.mesh_spec.kind = MeshSpec::Kind::Vertices;
  const int n = kind == ex01::LineKind::Lines ? 2 : 4;
  for (int i = 0; i < n; ++i) {
    o.mesh.positions.emplace_back(at(rng), at(rng), 0.0f);
    o.mesh.indices.push_back(std::uint32_t(i));
  }
  o.mesh.colors.assign(o.mesh.positions.size(), o.color);
  const ex01::LineStipple stipple{factor(rng), std::uint16_t(pattern(rng))};
  const ex01::LineStyle style{.kind = kind, .width = width, .stippled = stippled, .stipple = stipple};
  o.lines = style;
  s.objects.push_back(o);
  return s;
}

}  // namespace

// Random segments, widths 1 to 5, plain and stippled, pairs and strips: how
// often the CPU rasteriser and llvmpipe agree to the pixel. Measured when
// written (40 objects per case): 80-100 % of the objects exact, 0-0.74 % of
// the pixels differing, one pixel at an end of a segment or dash at a time
// (most at strips' shared vertices); bounded at 75 % and 1 %.
TEST(Ex01PointsLinesOracleRandom, RandomLinesAgreeWithMesaButForAFewEnds) {
  if (!oracle::fs::exists(oracle::solutionsModule())) GTEST_SKIP() << "no solutions module";
  std::mt19937 rng(19);
  for (const ex01::LineKind kind : {ex01::LineKind::Lines, ex01::LineKind::LineStrip})
    for (const bool stippled : {false, true})
      for (const float width : {1.0f, 2.0f, 3.0f, 5.0f}) {
        int exact = 0, objects = 0;
        std::size_t differing = 0, covered = 0;
        for (int t = 0; t < 40; ++t) {
          const Scene s = randomLines(rng, kind, width, stippled);
          const Renders r = renderBoth(s);
          const std::size_t d = differingPixels(r.phong, r.gl);
          exact += d == 0, ++objects, differing += d;
          covered += oracle::difference(r.phong, r.gl, s.background).covered;
        }
        std::printf("random %s%s width %g: %d/%d exact, %zu of %zu pixels differ\n",
                    kind == ex01::LineKind::Lines ? "lines" : "strips", stippled ? " stippled" : "", width, exact,
                    objects, differing, covered);
        EXPECT_GE(exact, objects * 3 / 4) << "width " << width << (stippled ? " stippled" : "");
        EXPECT_LE(double(differing), 0.01 * double(covered)) << "width " << width << (stippled ? " stippled" : "");
      }
}

// Lines that leave the window: both rasterisers clip them to the view volume
// first (the framework in clip coordinates, Liang-Barsky), so their pixels
// inside agree as well as those of lines inside it. Measured when written
// (strips, every other one stippled): 38-40 of 40 exact, at most 4 of 12,249
// pixels differing; bounded as above.
TEST(Ex01PointsLinesOracleRandom, ClippedLinesAgreeWithMesaButForAFewEnds) {
  if (!oracle::fs::exists(oracle::solutionsModule())) GTEST_SKIP() << "no solutions module";
  std::mt19937 rng(23);
  for (const float width : {1.0f, 3.0f, 6.0f}) {
    int exact = 0, objects = 0;
    std::size_t differing = 0, covered = 0;
    for (int t = 0; t < 40; ++t) {
      const Scene s = randomLines(rng, ex01::LineKind::LineStrip, width, t % 2 == 1, -40, 104);
      const Renders r = renderBoth(s);
      const std::size_t d = differingPixels(r.phong, r.gl);
      exact += d == 0, ++objects, differing += d;
      covered += oracle::difference(r.phong, r.gl, s.background).covered;
    }
    std::printf("clipped strips width %g: %d/%d exact, %zu of %zu pixels differ\n", width, exact, objects, differing,
                covered);
    EXPECT_GE(exact, objects * 3 / 4) << "width " << width;
    EXPECT_LE(double(differing), 0.01 * double(covered)) << "width " << width;
  }
}

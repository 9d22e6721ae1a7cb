// EX1.8 interpolateSmooth: the barycentric blend of three colors, alpha included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <tuple>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

// w0 c0 + w1 c1 + w2 c2 in double, and the scale its rounding error is
// relative to (sum of |wi ci|: a result may cancel to near zero).
struct Weighted {
  double value[4];
  double scale[4];
};

Weighted weightedSum(const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& w) {
  Weighted r{};
  for (int i = 0; i < 4; ++i) {
    const double a = double(w.x) * c0[i], b = double(w.y) * c1[i], c = double(w.z) * c2[i];
    r.value[i] = a + b + c;
    r.scale[i] = std::fabs(a) + std::fabs(b) + std::fabs(c);
  }
  return r;
}

// Returns whether all four channels matched.
bool expectInterpolated(const Ex01Table& ex01, const Color4& c0, const Color4& c1, const Color4& c2,
                        const Vec3& w, const std::string& why) {
  const Weighted expected = weightedSum(c0, c1, c2, w);
  const Color4 got = ex01.interpolateSmooth(c0, c1, c2, w);
  static const char* channel = "rgba";
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    const double tolerance = 1e-6 * expected.scale[i] + Limits::denorm_min();
    const bool channel_ok = std::fabs(got[i] - expected.value[i]) <= tolerance;
    ok = ok && channel_ok;
    EXPECT_TRUE(channel_ok) << "interpolateSmooth(c0 = " << str(c0) << ", c1 = " << str(c1)
                            << ", c2 = " << str(c2) << ", weights = " << str(w) << ")." << channel[i]
                            << " returned " << str(got[i]) << ", expected " << expected.value[i]
                            << " = w.x*c0 + w.y*c1 + w.z*c2 (within 1e-6 relative) [" << why << "]";
  }
  return ok;
}

void expectExactly(const Ex01Table& ex01, const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& w,
                   const Color4& expected, const std::string& why) {
  const Color4 got = ex01.interpolateSmooth(c0, c1, c2, w);
  EXPECT_TRUE(got == expected) << "interpolateSmooth(c0 = " << str(c0) << ", c1 = " << str(c1)
                               << ", c2 = " << str(c2) << ", weights = " << str(w) << ") returned "
                               << str(got) << ", expected exactly " << str(expected) << " [" << why << "]";
}

const Color4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 0.5f}, kBlue{0, 0, 1, 0};
const Color4 kOdd0{0.1f, 0.7f, 0.33f, 0.9f}, kOdd1{0.85f, 0.05f, 0.6f, 0.2f}, kOdd2{0.4f, 0.95f, 0.01f, 0.6f};

EX01_TEST(EX1_8_interpolateSmooth, CornersGiveVertexColors) {
  for (const auto& [a, b, c] : {std::tuple{kRed, kGreen, kBlue}, std::tuple{kOdd0, kOdd1, kOdd2}}) {
    expectExactly(ex01, a, b, c, {1, 0, 0}, a, "weights (1,0,0) give c0");
    expectExactly(ex01, a, b, c, {0, 1, 0}, b, "weights (0,1,0) give c1");
    expectExactly(ex01, a, b, c, {0, 0, 1}, c, "weights (0,0,1) give c2");
  }
}

EX01_TEST(EX1_8_interpolateSmooth, Centroid) {
  const float third = 1.0f / 3.0f;
  expectInterpolated(ex01, kRed, kGreen, kBlue, {third, third, third}, "centroid");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {third, third, third}, "centroid");
  const Color4 got = ex01.interpolateSmooth(kRed, kGreen, kBlue, {third, third, third});
  EXPECT_NEAR(got.r, 1.0 / 3.0, 1e-6)
      << "centroid of red, green, blue: r = " << str(got.r) << ", expected 1/3";
  EXPECT_NEAR(got.a, 0.5, 1e-6) << "centroid of alphas 1, 0.5, 0: a = " << str(got.a) << ", expected 0.5";
}

EX01_TEST(EX1_8_interpolateSmooth, AlphaIsInterpolated) {
  const Color4 c0{0, 0, 0, 0}, c1{0, 0, 0, 1}, c2{0, 0, 0, 0.25f};
  expectInterpolated(ex01, c0, c1, c2, {0.5f, 0.25f, 0.25f},
                     "alpha only: 0.5*0 + 0.25*1 + 0.25*0.25 = 0.3125");
  const Color4 got = ex01.interpolateSmooth(c0, c1, c2, {0.5f, 0.25f, 0.25f});
  EXPECT_EQ(got.a, 0.3125f) << "alpha 0.5*0 + 0.25*1 + 0.25*0.25 returned " << str(got.a)
                            << ", expected 0.3125";
}

EX01_TEST(EX1_8_interpolateSmooth, EdgeMidpoints) {
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {0.5f, 0.5f, 0}, "midpoint of edge c0-c1");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {0, 0.5f, 0.5f}, "midpoint of edge c1-c2");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {0.5f, 0, 0.5f}, "midpoint of edge c2-c0");
}

// A point outside the triangle: one weight negative, the sum still 1. The
// contract is the linear formula, so the result extrapolates (even outside [0,1]).
EX01_TEST(EX1_8_interpolateSmooth, OutsidePointExtrapolates) {
  expectInterpolated(ex01, kRed, kGreen, kBlue, {-0.5f, 0.75f, 0.75f}, "w0 < 0");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {1.25f, -0.5f, 0.25f}, "w1 < 0");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {0.6f, 0.6f, -0.2f}, "w2 < 0");
  expectInterpolated(ex01, kOdd0, kOdd1, kOdd2, {-1e-7f, 0.5f, 0.5000001f}, "w0 = -1e-7, just outside");
  const Color4 got = ex01.interpolateSmooth(kRed, kGreen, kBlue, {-0.5f, 0.75f, 0.75f});
  EXPECT_NEAR(got.r, -0.5, 1e-6) << "weights (-0.5, 0.75, 0.75): r = " << str(got.r)
                                 << ", expected -0.5 (no clamping)";
}

EX01_TEST(EX1_8_interpolateSmooth, ZeroAndHugeComponents) {
  const Color4 zero{0, 0, 0, 0};
  expectExactly(ex01, zero, zero, zero, {0.2f, 0.3f, 0.5f}, zero, "all colors zero");
  const Color4 huge{1e30f, 1e38f, 3e38f, 1e20f};
  expectExactly(ex01, huge, zero, zero, {1, 0, 0}, huge, "huge c0 at its corner");
  expectExactly(ex01, zero, zero, huge, {0, 0, 1}, huge, "huge c2 at its corner");
  expectInterpolated(ex01, huge, huge, huge, {0.2f, 0.3f, 0.5f}, "the same huge color at all three vertices");
  expectInterpolated(ex01, huge, zero, kOdd2, {0.25f, 0.25f, 0.5f}, "huge, zero and ordinary colors");
  const Color4 tiny{1e-30f, Limits::min(), 1e-20f, 1e-38f};
  expectInterpolated(ex01, tiny, tiny, zero, {0.5f, 0.25f, 0.25f}, "tiny components");
  const Color4 negative{-1e30f, -1, -0.0f, -1e-3f};
  expectInterpolated(ex01, negative, huge, zero, {0.5f, 0.25f, 0.25f}, "negative components");
}

EX01_TEST(EX1_8_interpolateSmooth, MatchesWeightedSumOnRandomInputs) {
  std::mt19937 rng(20240501u);
  std::uniform_real_distribution<float> color(-0.5f, 1.5f), weight(-0.5f, 1.5f);
  int failures = 0;
  for (int i = 0; i < 2000 && failures < 10; ++i) {
    const Color4 c0{color(rng), color(rng), color(rng), color(rng)};
    const Color4 c1{color(rng), color(rng), color(rng), color(rng)};
    const Color4 c2{color(rng), color(rng), color(rng), color(rng)};
    const float w0 = weight(rng), w1 = weight(rng);
    const Vec3 w{w0, w1, 1.0f - w0 - w1};
    if (!expectInterpolated(ex01, c0, c1, c2, w, "random case " + std::to_string(i))) ++failures;
  }
}

}  // namespace
}  // namespace shadelab::color_test

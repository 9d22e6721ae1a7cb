// Unit tests of exercise 01's math track (EX1.5-EX1.8), run against the module
// named by SHADELAB_IMPL (a path), by default SHADELAB_UNIT_IMPL (the solutions,
// or the exercises in a student kit). Every function is called through the
// module's table, exactly as the grader calls it.
//
// A stub that throws NotImplemented fails its tests with "EX1.n name is not
// implemented"; it never aborts the run. Expected values are computed here from
// the contracts in shadelab/api/ex01_color.h, never by calling a reference.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <tuple>

#include "unit_support.h"

namespace shadelab {
namespace {

using Limits = std::numeric_limits<float>;

// ---- the module under test (unit_support.h) ---------------------------------

// EX01_TEST(EX1_5_floatToUnorm8, Name) { ... uses `ex01` (const Ex01Table&) ... }
#define EX01_TEST(suite, name)                                                                  \
  void suite##_##name##_Body(const Ex01Table& ex01);                                            \
  TEST(suite, name) { unit::runGuarded(#suite, &unit::Loaded::ex01, suite##_##name##_Body); } \
  void suite##_##name##_Body(const Ex01Table& ex01)

// ---- how failures name their inputs ------------------------------------------

// Decimal (9 digits, enough to tell floats apart) and the exact hex form.
std::string str(float x) {
  if (std::isnan(x)) return std::signbit(x) ? "-NaN" : "NaN";
  if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
  if (x == 0.0f) return std::signbit(x) ? "-0.0" : "0.0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g (%a)", static_cast<double>(x), static_cast<double>(x));
  return buffer;
}

std::string str(const Color4& c) {
  return "(" + str(c.r) + ", " + str(c.g) + ", " + str(c.b) + ", " + str(c.a) + ")";
}

std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }

// ---- EX1.5 floatToUnorm8 -----------------------------------------------------

// The results the contract allows for c: clamp to [0,1] (NaN -> 0), then
// round(255 * c) with halves away from zero (only c = 0.5 is a half: 127.5).
//
// 255 * c is computed exactly here (a 24-bit by 8-bit product fits a double).
// Where the exact product lies within one float ulp of a half k + 0.5, a float
// computation (255.0f * c, as Mesa's _mesa_float_to_unorm and the reference
// do) may round the product onto the half and give k + 1 where the exact
// answer is k. The GL specification does not fix the precision of the
// multiplication, so both k and k + 1 are accepted there; everywhere else the
// result must be exact.
struct Unorm8Expectation {
  int low, high;  // accepted results: low..high (high == low or low + 1)
};

Unorm8Expectation expectedUnorm8(float c) {
  if (!(c > 0.0f)) return {0, 0};  // negative, zeros, NaN
  if (c >= 1.0f) return {255, 255};
  const double product = 255.0 * static_cast<double>(c);  // exact
  const int rounded = static_cast<int>(std::lround(product));
  const double floor = std::floor(product);
  const double half = floor + 0.5;
  const float half_f = static_cast<float>(half);
  const double ulp = static_cast<double>(std::nextafter(half_f, Limits::infinity()) - half_f);
  if (product != half && std::fabs(product - half) <= ulp)
    return {static_cast<int>(floor), static_cast<int>(floor) + 1};
  return {rounded, rounded};
}

std::string expectedText(const Unorm8Expectation& e) {
  return e.low == e.high ? std::to_string(e.low)
                         : std::to_string(e.low) + " or " + std::to_string(e.high) +
                               " (within one float ulp of the half; either rounding is accepted)";
}

void expectUnorm8(const Ex01Table& ex01, float c, const std::string& why = "") {
  const Unorm8Expectation e = expectedUnorm8(c);
  const int got = ex01.floatToUnorm8(c);
  EXPECT_TRUE(got >= e.low && got <= e.high)
      << "floatToUnorm8(" << str(c) << ") returned " << got << ", expected " << expectedText(e)
      << (why.empty() ? "" : " [" + why + "]");
}

void expectUnorm8Exactly(const Ex01Table& ex01, float c, int expected, const std::string& why) {
  // The independent rule must agree with the value this test states.
  const Unorm8Expectation e = expectedUnorm8(c);
  ASSERT_TRUE(e.low == expected && e.high == expected) << "test error for " << str(c);
  const int got = ex01.floatToUnorm8(c);
  EXPECT_EQ(got, expected) << "floatToUnorm8(" << str(c) << ") returned " << got << ", expected " << expected
                           << " [" << why << "]";
}

EX01_TEST(EX1_5_floatToUnorm8, ZeroOneAndHalf) {
  expectUnorm8Exactly(ex01, 0.0f, 0, "zero");
  expectUnorm8Exactly(ex01, -0.0f, 0, "negative zero");
  expectUnorm8Exactly(ex01, 1.0f, 255, "one");
  expectUnorm8Exactly(ex01, 0.5f, 128, "127.5 rounds half away from zero");
  expectUnorm8Exactly(ex01, std::nextafter(1.0f, 0.0f), 255, "largest float below 1: 254.99998");
  expectUnorm8Exactly(ex01, 0.25f, 64, "63.75");
  expectUnorm8Exactly(ex01, 0.75f, 191, "191.25");
}

EX01_TEST(EX1_5_floatToUnorm8, EveryByteRoundTrips) {
  for (int k = 0; k <= 255; ++k) {
    const float c = static_cast<float>(k) / 255.0f;
    const int got = ex01.floatToUnorm8(c);
    EXPECT_EQ(got, k) << "floatToUnorm8(" << str(c) << " = " << k << "/255) returned " << got << ", expected "
                      << k;
  }
}

// Around every rounding boundary (k + 0.5) / 255: the float nearest to it and
// its neighbours one ulp below and above.
EX01_TEST(EX1_5_floatToUnorm8, RoundingBoundaries) {
  for (int k = 0; k < 255; ++k) {
    const float boundary = static_cast<float>((k + 0.5) / 255.0);
    const std::string why = "next to the boundary (" + std::to_string(k) + " + 0.5) / 255";
    expectUnorm8(ex01, std::nextafter(boundary, 0.0f), why + ", 1 ulp below");
    expectUnorm8(ex01, boundary, why);
    expectUnorm8(ex01, std::nextafter(boundary, 2.0f), why + ", 1 ulp above");
    // Two ulps away the exact answer is always required.
    const float below = std::nextafter(std::nextafter(boundary, 0.0f), 0.0f);
    const float above = std::nextafter(std::nextafter(boundary, 2.0f), 2.0f);
    if (k != 127) {  // 127.5 is the one exact half; 0.5 itself is tested above
      expectUnorm8Exactly(ex01, below, k, why + ", 2 ulp below");
      expectUnorm8Exactly(ex01, above, k + 1, why + ", 2 ulp above");
    }
  }
}

EX01_TEST(EX1_5_floatToUnorm8, ClampsBelowZero) {
  for (float c :
       {-Limits::denorm_min(), -1e-7f, -0.001f, -0.5f, -1.0f, -2.0f, -255.0f, -1e30f, Limits::lowest()})
    expectUnorm8Exactly(ex01, c, 0, "negative clamps to 0");
}

EX01_TEST(EX1_5_floatToUnorm8, ClampsAboveOne) {
  for (float c : {std::nextafter(1.0f, 2.0f), 1.001f, 1.5f, 2.0f, 255.0f, 256.0f, 1e9f, 1e30f, Limits::max()})
    expectUnorm8Exactly(ex01, c, 255, "above 1 clamps to 255");
}

EX01_TEST(EX1_5_floatToUnorm8, TinyAndDenormal) {
  expectUnorm8Exactly(ex01, 1e-7f, 0, "255e-7 rounds to 0");
  expectUnorm8Exactly(ex01, Limits::min(), 0, "smallest normal float");
  expectUnorm8Exactly(ex01, Limits::min() / 2.0f, 0, "denormal");
  expectUnorm8Exactly(ex01, Limits::denorm_min(), 0, "smallest denormal");
  expectUnorm8Exactly(ex01, std::nextafter(Limits::min(), 0.0f), 0, "largest denormal");
  expectUnorm8Exactly(ex01, 0.001f, 0, "0.255 rounds to 0");
  expectUnorm8Exactly(ex01, 0.003f, 1, "0.765 rounds to 1");
}

EX01_TEST(EX1_5_floatToUnorm8, Infinities) {
  expectUnorm8Exactly(ex01, Limits::infinity(), 255, "+Inf clamps to 1");
  expectUnorm8Exactly(ex01, -Limits::infinity(), 0, "-Inf clamps to 0");
}

EX01_TEST(EX1_5_floatToUnorm8, NaNGivesZero) {
  const float nans[] = {Limits::quiet_NaN(), -Limits::quiet_NaN(), Limits::signaling_NaN(),
                        -Limits::signaling_NaN(), std::nanf("0x12345")};
  const char* names[] = {"quiet NaN", "negative quiet NaN", "signalling NaN", "negative signalling NaN",
                         "NaN with a payload"};
  for (std::size_t i = 0; i < std::size(nans); ++i) {
    const int got = ex01.floatToUnorm8(nans[i]);
    EXPECT_EQ(got, 0) << "floatToUnorm8(" << names[i] << ") returned " << got << ", expected 0";
  }
}

// A sparse sweep of every float in [0, 1] (every 4099th bit pattern) and some
// beyond, against the independent rule.
EX01_TEST(EX1_5_floatToUnorm8, Sweep) {
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  // All calls at once (unit::callMany: one round trip through the proxy).
  std::vector<std::tuple<float>> calls;
  for (std::uint32_t bits = 0; bits <= one + 4099u * 64u; bits += 4099u) calls.emplace_back(std::bit_cast<float>(bits));
  const std::vector<std::uint8_t> results = unit::callMany(ex01.floatToUnorm8, calls);
  int failures = 0;
  for (std::size_t k = 0; k < calls.size() && failures < 20; ++k) {
    const float c = std::get<0>(calls[k]);
    const Unorm8Expectation e = expectedUnorm8(c);
    const int got = results[k];
    if (got < e.low || got > e.high) {
      ++failures;
      ADD_FAILURE() << "floatToUnorm8(" << str(c) << ") returned " << got << ", expected " << expectedText(e);
    }
  }
}

// ---- EX1.6 unorm8ToFloat -----------------------------------------------------

EX01_TEST(EX1_6_unorm8ToFloat, EveryByteIsBOver255) {
  for (int b = 0; b <= 255; ++b) {
    const float expected = static_cast<float>(b) / 255.0f;  // correctly rounded b / 255
    const float got = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(expected))
        << "unorm8ToFloat(" << b << ") returned " << str(got) << ", expected " << b
        << " / 255.0f = " << str(expected)
        << " (divide by 255.0f; multiplying by 1/255.0f rounds differently)";
  }
}

EX01_TEST(EX1_6_unorm8ToFloat, InUnitIntervalAndIncreasing) {
  float previous = -1.0f;
  for (int b = 0; b <= 255; ++b) {
    const float got = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    EXPECT_TRUE(got >= 0.0f && got <= 1.0f)
        << "unorm8ToFloat(" << b << ") = " << str(got) << " is not in [0, 1]";
    EXPECT_GT(got, previous) << "unorm8ToFloat(" << b << ") = " << str(got) << " is not above unorm8ToFloat("
                             << b - 1 << ") = " << str(previous);
    previous = got;
  }
  EXPECT_EQ(ex01.unorm8ToFloat(0), 0.0f) << "unorm8ToFloat(0), expected 0";
  EXPECT_FALSE(std::signbit(ex01.unorm8ToFloat(0))) << "unorm8ToFloat(0) returned -0.0, expected +0.0";
  EXPECT_EQ(ex01.unorm8ToFloat(255), 1.0f) << "unorm8ToFloat(255), expected exactly 1";
}

EX01_TEST(EX1_6_unorm8ToFloat, RoundTripThroughFloatToUnorm8) {
  for (int b = 0; b <= 255; ++b) {
    const float f = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    const int back = ex01.floatToUnorm8(f);
    EXPECT_EQ(back, b) << "floatToUnorm8(unorm8ToFloat(" << b << ") = " << str(f) << ") returned " << back
                       << ", expected " << b;
  }
}

// ---- EX1.7 provokingVertex ---------------------------------------------------

EX01_TEST(EX1_7_provokingVertex, TriangleIsLastVertex) {
  EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Triangles, 3), 2)
      << "provokingVertex(Triangles, 3): GL_LAST_VERTEX_CONVENTION gives the last vertex, 2";
}

EX01_TEST(EX1_7_provokingVertex, QuadIsLastVertex) {
  EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Quads, 4), 3)
      << "provokingVertex(Quads, 4): GL_LAST_VERTEX_CONVENTION gives the last vertex, 3";
}

EX01_TEST(EX1_7_provokingVertex, PolygonIsFirstVertex) {
  for (int n = 3; n <= 64; ++n)
    EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Polygon, n), 0)
        << "provokingVertex(Polygon, " << n << "): a GL_POLYGON is flat-shaded with its first vertex, 0";
}

// ---- EX1.8 interpolateSmooth -------------------------------------------------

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

// ---- GL track ------------------------------------------------------------------

// EX1.1-EX1.4 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX1_GL_table, ex01, SHADELAB_EX01_FUNCTIONS)

}  // namespace
}  // namespace shadelab

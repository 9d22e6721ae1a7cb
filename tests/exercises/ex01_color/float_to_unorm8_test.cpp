// EX1.5 floatToUnorm8: clamp, then round(255 c) with halves away from zero; NaN gives 0.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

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

}  // namespace
}  // namespace shadelab::color_test

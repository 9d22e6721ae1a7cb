// EX2.5 distanceAttenuation: 1 / (k0 + k1 d + k2 d^2).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

std::string attenuationCall(float d, float k0, float k1, float k2) {
  return "distanceAttenuation(d = " + str(d) + ", k0 = " + str(k0) + ", k1 = " + str(k1) +
         ", k2 = " + str(k2) + ")";
}

void expectAttenuation(const Ex02Table& ex02, float d, float k0, float k1, float k2, double value,
                       const std::string& why, double abs_tol = 0) {
  const double expected = attenuationD(d, k0, k1, k2);
  ASSERT_NEAR(expected, value, 1e-9 * value + abs_tol) << "test error: " << why;
  expectClose(ex02.distanceAttenuation(d, k0, k1, k2), expected, kRel * expected + abs_tol,
              attenuationCall(d, k0, k1, k2), why);
}

EX02_TEST(EX2_5_distanceAttenuation, DefaultCoefficientsGiveOne) {
  // d^2 overflows float above 1.8e19; with k2 = 0 the d^2 term must still
  // vanish (k2 * (d * d) would be 0 * Inf = NaN; (k2 * d) * d is 0).
  for (float d : {0.0f, 1e-7f, 1.0f, 1000.0f, 1e19f, 1e20f, Limits::max()})
    expectAttenuation(ex02, d, 1, 0, 0, 1, "(k0, k1, k2) = (1, 0, 0), GL's default, is 1 at every distance");
}

EX02_TEST(EX2_5_distanceAttenuation, LightAtTheSurface) {
  expectAttenuation(ex02, 0, 2, 3, 5, 0.5, "d = 0: 1 / k0");
  expectAttenuation(ex02, 0, 0.25f, 0, 1, 4, "d = 0: 1 / k0 (above 1: no clamping)");
  expectAttenuation(ex02, 0, 1, 1, 1, 1, "d = 0: 1 / k0");
}

EX02_TEST(EX2_5_distanceAttenuation, OnlyLinear) {
  expectAttenuation(ex02, 4, 0, 0.5f, 0, 0.5, "1 / (0.5 d), d = 4");
  expectAttenuation(ex02, 0.5f, 0, 1, 0, 2, "1 / d, d = 0.5");
  expectAttenuation(ex02, 1e20f, 0, 1, 0, 1.0 / double(1e20f), "1 / d, d = 1e20");
}

EX02_TEST(EX2_5_distanceAttenuation, OnlyQuadratic) {
  expectAttenuation(ex02, 2, 0, 0, 1, 0.25, "1 / d^2, d = 2");
  expectAttenuation(ex02, 0.5f, 0, 0, 4, 1, "1 / (4 d^2), d = 0.5");
  expectAttenuation(ex02, 1e-3f, 0, 0, 1, 1.0 / (double(1e-3f) * double(1e-3f)), "1 / d^2, d = 1e-3: 1e6");
  expectAttenuation(ex02, 1e10f, 0, 0, 1, 1.0 / (double(1e10f) * double(1e10f)), "1 / d^2, d = 1e10: 1e-20");
}

EX02_TEST(EX2_5_distanceAttenuation, HugeDistanceIsTinyNotNaN) {
  // 1e-40 and below: a float denormal or 0 (d^2 overflows to Inf, 1 / Inf = 0).
  // Either is accepted (absolute 1e-38); NaN, Inf and negative values are not.
  const double tiny = 1e-38;
  expectAttenuation(ex02, 1e20f, 0, 0, 1, attenuationD(1e20f, 0, 0, 1), "1 / d^2, d = 1e20: 1e-40", tiny);
  expectAttenuation(ex02, 1e20f, 1, 1, 1, attenuationD(1e20f, 1, 1, 1), "d = 1e20, all coefficients 1", tiny);
  expectAttenuation(ex02, Limits::max(), 0, 0, 1, 0, "1 / d^2, d = FLT_MAX", tiny);
  expectAttenuation(ex02, Limits::max(), 1, 1, 0, attenuationD(Limits::max(), 1, 1, 0),
                    "1 / (1 + d), d = FLT_MAX", tiny);
}

EX02_TEST(EX2_5_distanceAttenuation, MatchesFormula) {
  std::uniform_real_distribution<float> k(0.0f, 2.0f), d(0.0f, 100.0f);
  int failures = 0;
  for (int i = 0; i < 500 && failures < 10; ++i) {
    const float k0 = i % 4 == 0 ? 0.0f : k(rng()), k1 = i % 3 == 0 ? 0.0f : k(rng());
    const float k2 = k0 == 0 && k1 == 0 ? 0.5f + k(rng()) : (i % 5 == 0 ? 0.0f : k(rng()));
    const float dist = i % 7 == 0 ? 0.5f + d(rng()) : d(rng());
    if (k0 == 0 && dist == 0) continue;
    const double expected = attenuationD(dist, k0, k1, k2);
    const float got = ex02.distanceAttenuation(dist, k0, k1, k2);
    const bool ok = std::fabs(got - expected) <= kRel * expected;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << attenuationCall(dist, k0, k1, k2) << " returned " << str(got)
                    << ", expected 1 / (k0 + k1 d + k2 d^2) = " << str(expected) << " (within 1e-5 relative)";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

// EX2.6 spotlightFactor: the spot cone and its exponent.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <random>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

std::string spotCall(const Vec3& ltp, const Vec3& dir, float e, float cutoff) {
  return "spotlightFactor(light_to_point = " + str(ltp) + ", spot_direction = " + str(dir) +
         ", exponent = " + str(e) + ", cutoff = " + str(cutoff) + ")";
}

void expectSpot(const Ex02Table& ex02, const Vec3& ltp, const Vec3& dir, float e, float cutoff,
                const std::string& why, bool exact_zero = false) {
  const Spot s = spotD(dbl(ltp), dbl(dir), e, cutoff);
  expectFactor(ex02.spotlightFactor(ltp, dir, e, cutoff), s.value, s.tol, exact_zero,
               spotCall(ltp, dir, e, cutoff), why);
}

void expectSpotIs(const Ex02Table& ex02, const Vec3& ltp, const Vec3& dir, float e, float cutoff,
                  double value, const std::string& why) {
  ASSERT_NEAR(spotD(dbl(ltp), dbl(dir), e, cutoff).value, value, 1e-6 + 1e-6 * value)
      << "test error: " << why;
  expectSpot(ex02, ltp, dir, e, cutoff, why, true);
}

const Vec3 kDown{0, 0, -1};

EX02_TEST(EX2_6_spotlightFactor, Cutoff180IsAlwaysOne) {
  for (float e : {0.0f, 1.0f, 128.0f})
    for (const Vec3& ltp : {kDown, Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0.6f, 0, -0.8f)})
      for (const Vec3& dir : {kDown, Vec3(0, 0, -5), Vec3(3, 0, 4)})
        expectSpotIs(ex02, ltp, dir, e, 180, 1,
                     "cutoff 180 is not a spot: 1 whatever the direction and exponent");
}

EX02_TEST(EX2_6_spotlightFactor, Cutoff90IsTheHalfSpace) {
  const Vec3 dir{0, 0, 1};
  expectSpotIs(ex02, atCosine(0.5f), dir, 1, 90, 0.5, "c = 0.5, exponent 1");
  expectSpotIs(ex02, atCosine(0.5f), dir, 0, 90, 1, "c = 0.5, exponent 0");
  expectSpotIs(ex02, atCosine(0.5f), dir, 128, 90, std::pow(0.5, 128),
               "c = 0.5, exponent 128: 2^-128 (denormal)");
  expectSpotIs(ex02, atCosine(1e-4f), dir, 1, 90, double(1e-4f), "c = +1e-4: inside");
  expectSpotIs(ex02, atCosine(1e-4f), dir, 0, 90, 1, "c = +1e-4, exponent 0: inside, 1");
  expectSpotIs(ex02, atCosine(-1e-4f), dir, 0, 90, 0, "c = -1e-4, exponent 0: outside, 0");
  expectSpotIs(ex02, atCosine(-1e-4f), dir, 1, 90, 0, "c = -1e-4: outside");
  expectSpotIs(ex02, atCosine(0), dir, 1, 90, 0, "c = 0 exactly, exponent 1: 0 in or out");
  expectSpotIs(ex02, atCosine(-0.5f), dir, 0, 90, 0, "c = -0.5: outside");
  expectSpotIs(ex02, -dir, dir, 0, 90, 0, "c = -1: outside");
}

EX02_TEST(EX2_6_spotlightFactor, Cutoff90BaseJustBelowZero) {
  // c = -1e-8: cos(90 deg) = 0 puts it outside (0); cosf(90 deg in float) =
  // -4.4e-8 puts it inside, where c^exponent is negative (odd exponents) or
  // NaN unless the base is clamped. Both 0 and a tiny non-negative value are
  // accepted here; negative values and NaN are not.
  const Vec3 ltp{1, 0, -1e-8f};
  for (float e : {1.0f, 3.0f, 2.5f}) {
    const float got = ex02.spotlightFactor(ltp, {0, 0, 1}, e, 90);
    EXPECT_TRUE(got >= 0.0f && got <= 1e-7f)
        << spotCall(ltp, {0, 0, 1}, e, 90) << " returned " << str(got)
        << ", expected 0 (or a tiny non-negative value; never negative or NaN) [c = -1e-8]";
  }
}

EX02_TEST(EX2_6_spotlightFactor, Cutoff0IsOnlyTheAxis) {
  // GL 2.1 spec (and the contract): inside is c >= cos(0) = 1, so a point
  // exactly on the axis (c = 1) gets 1^exponent = 1. Mesa 22.3 tests strictly
  // (c > cos) and gives 0 there (docs/gl-numerics.md §2.3); this checks the spec.
  for (float e : {0.0f, 1.0f, 128.0f}) {
    expectSpotIs(ex02, kDown, {0, 0, -5}, e, 0, 1, "cutoff 0, exactly on the axis: GL spec 1 (Mesa: 0)");
    expectSpotIs(ex02, kDown, kDown, e, 0, 1, "cutoff 0, exactly on the axis: GL spec 1 (Mesa: 0)");
    // 1e-3 rad off the axis: c = 1 - 5e-7 < 1 in float too.
    const Vec3 off = toFloat(normalizedOrZero({1e-3, 0, -1}));
    expectSpotIs(ex02, off, kDown, e, 0, 0, "cutoff 0, 1e-3 rad off the axis: outside");
    expectSpotIs(ex02, Vec3(1, 0, 0), kDown, e, 0, 0, "cutoff 0, perpendicular: outside");
    expectSpotIs(ex02, -kDown, kDown, e, 0, 0, "cutoff 0, behind the light: outside");
  }
}

EX02_TEST(EX2_6_spotlightFactor, ExponentZeroInsideIsOne) {
  expectSpotIs(ex02, atCosine(0.8f), kZ, 0, 45, 1, "c = 0.8 inside cutoff 45, exponent 0");
  expectSpotIs(ex02, kZ, kZ, 0, 45, 1, "on the axis, exponent 0");
  expectSpotIs(ex02, atCosine(0.6f), kZ, 0, 45, 0, "c = 0.6 outside cutoff 45 (cos 45 = 0.7071), exponent 0");
}

EX02_TEST(EX2_6_spotlightFactor, Exponent128) {
  expectSpotIs(ex02, atCosine(0.99f), kZ, 128, 30, 0.276252, "c = 0.99: 0.99^128 = 0.2763");
  expectSpotIs(ex02, atCosine(0.999f), kZ, 128, 30, 0.879798, "c = 0.999: 0.999^128 = 0.8798");
  expectSpotIs(ex02, kZ, kZ, 128, 30, 1, "on the axis: 1^128 = 1");
  expectSpotIs(ex02, atCosine(0.8f), kZ, 128, 45, std::pow(0.8, 128), "c = 0.8: 0.8^128 = 4e-13");
}

EX02_TEST(EX2_6_spotlightFactor, ConeBoundary) {
  // 1e-4 inside and outside the cone, in cosine.
  for (float cutoff : {1.0f, 30.0f, 45.0f, 60.0f, 89.0f}) {
    const double edge = cosCutoff(cutoff);
    const Vec3 inside = atCosine(static_cast<float>(edge + 1e-4)),
               outside = atCosine(static_cast<float>(edge - 1e-4));
    const std::string at = "cutoff " + str(cutoff) + " (cos = " + str(edge) + "), c = cos ";
    for (float e : {0.0f, 2.0f, 128.0f}) {
      expectSpot(ex02, inside, kZ, e, cutoff, at + "+ 1e-4: inside, c^exponent");
      expectSpotIs(ex02, outside, kZ, e, cutoff, 0, at + "- 1e-4: outside, 0");
    }
    expectSpotIs(ex02, inside, kZ, 0, cutoff, 1, at + "+ 1e-4, exponent 0: 1");
  }
}

EX02_TEST(EX2_6_spotlightFactor, SpotDirectionOfAnyLength) {
  // spot_direction (3, 0, 4) has length 5; the result must be that of (0.6, 0, 0.8).
  const Vec3 unit{0.6f, 0, 0.8f};
  const Vec3 ltp = toFloat(normalizedOrZero({0.5, 0.1, 0.9}));
  for (float length : {5.0f, 0.5f, 1000.0f, 1e-3f}) {
    const Vec3 dir = unit * length;
    for (float e : {0.0f, 1.0f, 30.0f, 128.0f}) {
      expectSpot(ex02, ltp, dir, e, 30, "spot_direction of length " + str(length));
      const float normalized = ex02.spotlightFactor(ltp, unit, e, 30);
      const float scaled = ex02.spotlightFactor(ltp, dir, e, 30);
      const double tol = spotD(dbl(ltp), dbl(unit), e, 30).tol;
      EXPECT_NEAR(scaled, normalized, 2 * tol)
          << spotCall(ltp, dir, e, 30) << " returned " << str(scaled) << " but " << spotCall(ltp, unit, e, 30)
          << " returned " << str(normalized) << ": the spot direction's length must not matter";
    }
  }
  expectSpotIs(ex02, kDown, {0, 0, -5}, 10, 45, 1, "spot_direction (0, 0, -5), on the axis");
}

EX02_TEST(EX2_6_spotlightFactor, MatchesFormula) {
  const float cutoffs[] = {0.5f, 10, 30, 45, 60, 89.5f, 90, 180};
  const float exponents[] = {0, 1, 2.5f, 10, 128};
  std::uniform_real_distribution<float> length(0.1f, 10.0f);
  int failures = 0;
  for (int i = 0; i < 2000 && failures < 10; ++i) {
    const Vec3 ltp = randomUnit(), dir = randomUnit() * length(rng());
    const float cutoff = cutoffs[i % std::size(cutoffs)], e = exponents[(i / 8) % std::size(exponents)];
    const double c = glm::dot(dbl(ltp), normalizedOrZero(dbl(dir)));
    if (cutoff != 180 && std::fabs(c - cosCutoff(cutoff)) < 1e-4) continue;  // away from the edge
    const Spot s = spotD(dbl(ltp), dbl(dir), e, cutoff);
    const float got = ex02.spotlightFactor(ltp, dir, e, cutoff);
    const bool ok = std::fabs(got - s.value) <= s.tol && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << spotCall(ltp, dir, e, cutoff) << " returned " << str(got) << ", expected "
                    << str(s.value) << " (within " << str(s.tol) << ") [c = " << str(c) << "]";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

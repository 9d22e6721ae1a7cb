// EX2.2 lambert: max(n.l, 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

void expectLambert(const Ex02Table& ex02, const Vec3& n, const Vec3& l, double expected, double tol,
                   const std::string& why) {
  expectClose(ex02.lambert(n, l), expected, tol, vectorsCall("lambert", n, "n", l, "l"), why);
}

EX02_TEST(EX2_2_lambert, HeadOnAndOblique) {
  expectLambert(ex02, {0, 0, 1}, {0, 0, 1}, 1, kBaseError, "l = n");
  expectLambert(ex02, {0, 0, 1}, {0.6f, 0, 0.8f}, 0.8, kBaseError, "n.l = 0.8");
  const Vec3 skew = toFloat(normalizedOrZero({1, 2, 2}));
  expectLambert(ex02, skew, skew, 1, kBaseError, "l = n = (1, 2, 2) / 3");
  expectLambert(ex02, skew, {0, 0, 1}, 2.0 / 3.0, kBaseError, "n = (1, 2, 2) / 3, l = +z: n.l = 2/3");
}

EX02_TEST(EX2_2_lambert, ZeroAndTiny) {
  expectLambert(ex02, {0, 0, 1}, {1, 0, 0}, 0, 0, "n.l = 0 exactly");
  expectLambert(ex02, {0, 0, 1}, {1, 0, 1e-7f}, double(1e-7f), kRel * 1e-7, "n.l = +1e-7: not clamped");
  expectLambert(ex02, {0, 0, 1}, {1, 0, -1e-7f}, 0, 0, "n.l = -1e-7: max(n.l, 0) = 0");
}

EX02_TEST(EX2_2_lambert, NegativeGivesZero) {
  expectLambert(ex02, {0, 0, 1}, {0.6f, 0, -0.8f}, 0, 0, "n.l = -0.8: max(n.l, 0) = 0, never negative");
  expectLambert(ex02, {0, 0, 1}, {0, 0, -1}, 0, 0, "l = -n: n.l = -1 gives 0");
  const Vec3 skew = toFloat(normalizedOrZero({1, 2, 2}));
  expectLambert(ex02, skew, -skew, 0, 0, "l = -n: n.l = -1 gives 0");
}

EX02_TEST(EX2_2_lambert, MatchesFormula) {
  int failures = 0;
  for (int i = 0; i < 500 && failures < 10; ++i) {
    const Vec3 n = randomUnit(), l = randomUnit();
    const double nl = glm::dot(dbl(n), dbl(l));
    const float got = ex02.lambert(n, l);
    const double expected = std::max(nl, 0.0);
    const bool ok = std::fabs(got - expected) <= kBaseError && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << vectorsCall("lambert", n, "n", l, "l") << " returned " << str(got)
                    << ", expected max(n.l, 0) = " << str(expected) << " (within " << str(kBaseError)
                    << ", never negative)";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

// EX2.1 reflect: the mirror of l about n, r = -l + 2 (n.l) n.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

void expectReflect(const Ex02Table& ex02, const Vec3& l, const Vec3& n, const D3& expected, double tol,
                   const std::string& why) {
  expectVecClose(ex02.reflect(l, n), expected, tol, vectorsCall("reflect", l, "l", n, "n"), why);
}

EX02_TEST(EX2_1_reflect, KnownCase) {
  // n.l = 0.8: r = -(0.6, 0, 0.8) + 1.6 (0, 0, 1) = (-0.6, 0, 0.8).
  expectReflect(ex02, {0.6f, 0, 0.8f}, {0, 0, 1}, {-0.6, 0, 0.8}, kVectorTol,
                "r = -l + 2 (n.l) n mirrors l about n; l - 2 (n.l) n would give (0.6, 0, -0.8)");
  expectReflect(ex02, {0, 0.6f, 0.8f}, {0, 1, 0}, {0, 0.6, -0.8}, kVectorTol, "n = +y, n.l = 0.6");
}

EX02_TEST(EX2_1_reflect, LightOnTheNormalReflectsToItself) {
  const Vec3 skew = toFloat(normalizedOrZero({1, 2, 2}));
  for (const Vec3& n : {Vec3(0, 0, 1), Vec3(0, -1, 0), skew}) {
    expectReflect(ex02, n, n, dbl(n), kVectorTol, "l = n: r = l");
    expectReflect(ex02, -n, n, -dbl(n), kVectorTol,
                  "l = -n (below the surface): the formula gives r = l = -n");
  }
}

EX02_TEST(EX2_1_reflect, GrazingLight) {
  // n.l = 0 exactly: r = -l, with no rounding at all.
  expectReflect(ex02, {1, 0, 0}, {0, 0, 1}, {-1, 0, 0}, 0, "grazing l, n.l = 0: r = -l exactly");
  expectReflect(ex02, {0.6f, 0.8f, 0}, {0, 0, 1}, {-0.6f, -0.8f, 0}, 0, "grazing l, n.l = 0: r = -l exactly");
  // n.l = +-1e-7.
  expectReflect(ex02, {1, 0, 1e-7f}, {0, 0, 1}, {-1, 0, double(1e-7f)}, 1e-12, "n.l = 1e-7");
  expectReflect(ex02, {1, 0, -1e-7f}, {0, 0, 1}, {-1, 0, -double(1e-7f)}, 1e-12, "n.l = -1e-7");
}

EX02_TEST(EX2_1_reflect, MatchesFormulaUnitAndKeepsTheAngle) {
  int failures = 0;
  for (int i = 0; i < 500 && failures < 10; ++i) {
    const Vec3 l = randomUnit(), n = randomUnit();
    const D3 expected = reflectD(dbl(l), dbl(n));
    const Vec3 r = ex02.reflect(l, n);
    const std::string call = vectorsCall("reflect", l, "l", n, "n");
    const bool formula = std::fabs(r.x - expected.x) <= kVectorTol &&
                         std::fabs(r.y - expected.y) <= kVectorTol &&
                         std::fabs(r.z - expected.z) <= kVectorTol;
    const double length = std::sqrt(glm::dot(dbl(r), dbl(r)));
    const double nr = glm::dot(dbl(n), dbl(r)), nl = glm::dot(dbl(n), dbl(l));
    const bool unit = std::fabs(length - 1.0) <= kVectorTol;
    const bool angle = std::fabs(nr - nl) <= kVectorTol;
    if (!(formula && unit && angle)) ++failures;
    EXPECT_TRUE(formula) << call << " returned " << str(r) << ", expected -l + 2 (n.l) n = " << str(expected);
    EXPECT_TRUE(unit) << call << " returned " << str(r) << " of length " << str(length) << ", expected 1";
    EXPECT_TRUE(angle) << call << " returned " << str(r) << " with n.r = " << str(nr)
                       << ", expected n.l = " << str(nl);
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

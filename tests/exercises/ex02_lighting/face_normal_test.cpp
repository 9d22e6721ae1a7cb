// EX2.8 faceNormal: the normalized (p1 - p0) x (p2 - p0), or (0, 0, 0).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

std::string faceCall(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  return "faceNormal(" + str(p0) + ", " + str(p1) + ", " + str(p2) + ")";
}

void expectFace(const Ex02Table& ex02, const Vec3& p0, const Vec3& p1, const Vec3& p2, const D3& expected,
                double tol, const std::string& why) {
  expectVecClose(ex02.faceNormal(p0, p1, p2), expected, tol, faceCall(p0, p1, p2), why);
}

// The unit normal, or (0, 0, 0); never NaN. For triangles so small or large
// that the squared length of the cross product underflows or overflows float.
void expectUnitOrZero(const Ex02Table& ex02, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                      const D3& direction, const std::string& why) {
  const Vec3 got = ex02.faceNormal(p0, p1, p2);
  const D3 g = dbl(got);
  const bool zero = got == Vec3(0.0f);
  const bool unit = std::fabs(glm::length(g) - 1.0) <= 1e-3 && glm::dot(g, direction) >= 0.999;
  EXPECT_TRUE(zero || unit) << faceCall(p0, p1, p2) << " returned " << str(got) << ", expected "
                            << str(direction) << " (within 1e-3) or (0, 0, 0), never NaN [" << why << "]";
}

EX02_TEST(EX2_8_faceNormal, CounterClockwiseIsFront) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  expectFace(ex02, a, b, c, {0, 0, 1}, 0, "counter-clockwise in the xy plane: +z");
  expectFace(ex02, b, c, a, {0, 0, 1}, 0, "the same triangle, rotated vertex order: +z");
  expectFace(ex02, a, c, b, {0, 0, -1}, 0, "clockwise: -z");
  expectFace(ex02, {0, 0, 0}, {0, 0, 5}, {0, 2, 0}, {-1, 0, 0}, 0,
             "(p1 - p0) x (p2 - p0) = (0,0,5) x (0,2,0)");
}

EX02_TEST(EX2_8_faceNormal, SkewAndLarge) {
  expectFace(ex02, {1, 2, 3}, {4, 6, 3}, {1, 2, 8}, normalizedOrZero(glm::cross(D3(3, 4, 0), D3(0, 0, 5))),
             kVectorTol, "(3,4,0) x (0,0,5) = (20,-15,0)");
  expectFace(ex02, {0, 0, 0}, {1000, 0, 0}, {0, 0.001f, 0}, {0, 0, 1}, kVectorTol, "a long thin triangle");
  expectUnitOrZero(ex02, {0, 0, 0}, {1e15f, 0, 0}, {0, 1e15f, 0}, {0, 0, 1},
                   "coordinates 1e15: the squared cross product overflows float");
}

EX02_TEST(EX2_8_faceNormal, DegenerateGivesZero) {
  expectFace(ex02, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 0, 0}, 0, "collinear: (0, 0, 0), no NaN");
  expectFace(ex02, {1, 2, 3}, {2, 4, 6}, {3, 6, 9}, {0, 0, 0}, 0, "collinear: (0, 0, 0), no NaN");
  expectFace(ex02, {1, 2, 3}, {1, 2, 3}, {4, 5, 6}, {0, 0, 0}, 0, "two equal vertices: (0, 0, 0)");
  expectFace(ex02, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {0, 0, 0}, 0, "one point: (0, 0, 0)");
}

EX02_TEST(EX2_8_faceNormal, TinyTriangleIsUnitOrZero) {
  for (float s : {1e-10f, 1e-15f, 1e-19f, 1e-20f, 1e-30f})
    expectUnitOrZero(
        ex02, {0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, 1},
        "a counter-clockwise triangle of size " + str(s) + ": its cross product underflows float");
  expectUnitOrZero(ex02, {0, 0, 0}, {0, 1e-20f, 0}, {1e-20f, 0, 0}, {0, 0, -1}, "clockwise, size 1e-20");
}

EX02_TEST(EX2_8_faceNormal, MatchesFormula) {
  std::uniform_real_distribution<float> coord(-10.0f, 10.0f);
  int failures = 0;
  for (int i = 0; i < 500 && failures < 10; ++i) {
    const Vec3 p0{coord(rng()), coord(rng()), coord(rng())}, p1{coord(rng()), coord(rng()), coord(rng())},
        p2{coord(rng()), coord(rng()), coord(rng())};
    const D3 a = dbl(p1) - dbl(p0), b = dbl(p2) - dbl(p0), cross = glm::cross(a, b);
    if (glm::length(cross) < 0.1 * glm::length(a) * glm::length(b)) continue;  // well-conditioned only
    const D3 expected = normalizedOrZero(cross);
    const Vec3 got = ex02.faceNormal(p0, p1, p2);
    const bool ok = glm::length(dbl(got) - expected) <= 1e-5;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << faceCall(p0, p1, p2) << " returned " << str(got) << ", expected " << str(expected)
                    << " = normalize((p1 - p0) x (p2 - p0)) (within 1e-5)";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

// EX4.1 fogCoordinate: |z_e|, the eye-space depth OpenGL implementations use
// for the distance to the eye.
#include <gtest/gtest.h>

#include "fog_support.h"

namespace shadelab::fog_test {
namespace {

void expectCoordinate(const Ex04Table& ex04, const Vec3& eye, float expected, const std::string& why) {
  const float got = ex04.fogCoordinate(eye);
  EXPECT_EQ(got, expected) << "fogCoordinate((" << str(eye.x) << ", " << str(eye.y) << ", " << str(eye.z)
                           << ")) returned " << str(got) << ", expected " << str(expected) << " [" << why
                           << "]";
}

EX04_TEST(EX4_1_fogCoordinate, InFrontOfTheEyeItIsTheDepth) {
  expectCoordinate(ex04, {0, 0, -5}, 5, "straight ahead, 5 units away");
  expectCoordinate(ex04, {0, 0, -0.25f}, 0.25f, "near the eye");
  expectCoordinate(ex04, {0, 0, -1e30f}, 1e30f, "very far");
}

EX04_TEST(EX4_1_fogCoordinate, XAndYDoNotCount) {
  // Off-axis points at the same depth get the same fog: |z|, not the distance sqrt(x^2 + y^2 + z^2).
  expectCoordinate(ex04, {3, 4, -5}, 5, "|z| = 5, though the point is sqrt(50) away");
  expectCoordinate(ex04, {-100, 0, -1}, 1, "far to the side, depth 1");
  expectCoordinate(ex04, {0, 1e30f, -2}, 2, "huge y must not overflow into the result");
}

EX04_TEST(EX4_1_fogCoordinate, BehindOrAtTheEyeItIsTheAbsoluteValue) {
  expectCoordinate(ex04, {0, 0, 5}, 5, "behind the eye: |z|, not -z");
  expectCoordinate(ex04, {0, 0, 0}, 0, "at the eye");
  expectCoordinate(ex04, {1, 1, -0.0f}, 0, "-0 gives 0");
}

}  // namespace
}  // namespace shadelab::fog_test

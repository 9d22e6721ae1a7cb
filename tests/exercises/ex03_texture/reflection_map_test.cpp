// EX3.19 reflectionVector and EX3.20 sphereMapCoords: the texture coordinates
// GL_REFLECTION_MAP and GL_SPHERE_MAP generate (GL 2.1 §2.11.4). Expected
// values are computed here in double from the formulas; the function works in
// float, so a result is within a few float roundings of it (kGenTol).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// A few roundings of numbers of size <= 4: u, n . u and the products.
constexpr double kGenTol = 4e-6;

glm::dvec3 expectedReflection(const Vec3& p, const Vec3& n) {
  const glm::dvec3 position(p), normal(n);
  const double length = glm::length(position);
  const glm::dvec3 u = length > 0 ? position / length : glm::dvec3(0);
  return u - 2 * glm::dot(normal, u) * normal;
}

glm::dvec2 expectedSphereMap(const Vec3& p, const Vec3& n) {
  const glm::dvec3 r = expectedReflection(p, n);
  const double m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
  if (m == 0) return {0.5, 0.5};
  return {r.x / m + 0.5, r.y / m + 0.5};
}

std::string call(const char* name, const Vec3& p, const Vec3& n) {
  return std::string(name) + "(" + str(p) + ", " + str(n) + ")";
}

void expectReflection(const Ex03Table& ex03, const Vec3& p, const Vec3& n, const glm::dvec3& want,
                      const std::string& why) {
  const Vec3 got = ex03.reflectionVector(p, n);
  const double error = glm::length(glm::dvec3(got) - want);
  EXPECT_TRUE(error <= kGenTol) << call("reflectionVector", p, n) << " returned " << str(got) << ", expected "
                                << str(Vec3(want)) << " [" << why << "]";
}

void expectSphereMap(const Ex03Table& ex03, const Vec3& p, const Vec3& n, const glm::dvec2& want,
                     const std::string& why) {
  const Vec2 got = ex03.sphereMapCoords(p, n);
  const double error = std::fmax(std::fabs(got.x - want.x), std::fabs(got.y - want.y));
  EXPECT_TRUE(error <= kGenTol) << call("sphereMapCoords", p, n) << " returned " << str(got) << ", expected "
                                << str(Vec2(want)) << " [" << why << "]";
}

EX03_TEST(EX3_19_reflectionVector, MirrorsTheEye) {
  expectReflection(ex03, {0, 0, -3}, {0, 0, 1}, {0, 0, 1}, "facing the eye: straight back");
  expectReflection(ex03, {0, 0, -3}, {1, 0, 0}, {0, 0, -1}, "seen edge-on: the ray goes on (n . u = 0)");
  const float h = static_cast<float>(std::sqrt(0.5));
  expectReflection(ex03, {0, 0, -2}, {h, 0, h}, {1, 0, 0}, "a 45-degree mirror turns the ray by 90 degrees");
  expectReflection(ex03, {3, 4, 0}, {0, 1, 0}, {0.6, -0.8, 0}, "u = p / |p| = (0.6, 0.8, 0), y mirrored");
  expectReflection(ex03, {0, 0, -5}, {0, 0, -1}, {0, 0, 1},
                   "a normal facing away reflects the same: the formula has n twice");
}

EX03_TEST(EX3_19_reflectionVector, TheEyeItselfGivesZero) {
  expectReflection(ex03, {0, 0, 0}, {0, 0, 1}, {0, 0, 0}, "p = 0: u = (0, 0, 0) as the contract says, not NaN");
  expectReflection(ex03, {-0.0f, 0, -0.0f}, {0, 1, 0}, {0, 0, 0}, "p = -0: still the eye");
}

// Only the direction of p matters: near the eye or far away.
EX03_TEST(EX3_19_reflectionVector, DistanceDoesNotMatter) {
  const Vec3 n = glm::normalize(Vec3(0.3f, -0.4f, 0.86f));
  const Vec3 direction(0.2f, 0.5f, -1);
  const glm::dvec3 want = expectedReflection(direction, n);
  for (float scale : {1e-15f, 1e-6f, 1.0f, 1e6f, 1e15f})
    expectReflection(ex03, direction * scale, n, want, "p scaled by " + str(scale) + ": u is p / |p|");
}

EX03_TEST(EX3_19_reflectionVector, RandomVerticesMatchFormula) {
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p(uniform(-5, 5), uniform(-5, 5), uniform(-20, -0.1f));
    const Vec3 n = glm::normalize(Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) + Vec3(0, 0, 1e-3f));
    expectReflection(ex03, p, n, expectedReflection(p, n), "r = u - 2 (n . u) n");
    if (testing::Test::HasFailure()) return;
  }
}

EX03_TEST(EX3_20_sphereMapCoords, TheMirrorBallsPicture) {
  expectSphereMap(ex03, {0, 0, -3}, {0, 0, 1}, {0.5, 0.5}, "facing the eye: r = (0, 0, 1), the picture's centre");
  const float h = static_cast<float>(std::sqrt(0.5));
  // r = (1, 0, 0): m = 2 sqrt(2), s = 1/2 + 1/(2 sqrt 2).
  expectSphereMap(ex03, {0, 0, -2}, {h, 0, h}, {0.5 + 0.5 / std::sqrt(2.0), 0.5}, "r = (1, 0, 0): m = 2 sqrt(2)");
  expectSphereMap(ex03, {0, 0, -2}, {0, h, h}, {0.5, 0.5 + 0.5 / std::sqrt(2.0)}, "r = (0, 1, 0): t, not s");
  expectSphereMap(ex03, {3, 4, 0}, {0, 1, 0}, expectedSphereMap({3, 4, 0}, {0, 1, 0}), "u = (0.6, 0.8, 0)");
}

// r = (0, 0, -1), the ray going on past a surface seen edge-on along -z: m = 0.
EX03_TEST(EX3_20_sphereMapCoords, StraightOnGivesTheCentre) {
  expectSphereMap(ex03, {0, 0, -3}, {1, 0, 0}, {0.5, 0.5}, "m = 0: s = t = 1/2, as the contract says, not NaN");
  expectSphereMap(ex03, {0, 0, 0}, {0, 0, 1}, {0.5, 0.5}, "the eye itself: r = 0, m = 2, s = t = 1/2");
}

// Every direction lands in the disk of radius 1/2 around (1/2, 1/2).
EX03_TEST(EX3_20_sphereMapCoords, RandomVerticesStayInTheDisk) {
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p(uniform(-5, 5), uniform(-5, 5), uniform(-20, -0.1f));
    const Vec3 n = glm::normalize(Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) + Vec3(0, 0, 1e-3f));
    const glm::dvec2 want = expectedSphereMap(p, n);
    expectSphereMap(ex03, p, n, want, "m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2)");
    const Vec2 got = ex03.sphereMapCoords(p, n);
    EXPECT_LE(glm::length(glm::dvec2(got) - glm::dvec2(0.5)), 0.5 + kGenTol)
        << call("sphereMapCoords", p, n) << " returned " << str(got) << ", outside the ball's picture";
    if (testing::Test::HasFailure()) return;
  }
}

}  // namespace
}  // namespace shadelab::texture_test

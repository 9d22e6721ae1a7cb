// EX2.10 normalMatrix: the inverse transpose of the modelview's upper-left 3x3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

// The inverse transpose of the upper-left 3x3 in double: with columns a, b, c
// of M, inverse(M)^T has columns (b x c, c x a, a x b) / det.
glm::dmat3 expectedNormalMatrix(const Mat4& modelview) {
  const D3 a = dbl(Vec3(modelview[0])), b = dbl(Vec3(modelview[1])), c = dbl(Vec3(modelview[2]));
  const double det = glm::dot(a, glm::cross(b, c));
  return glm::dmat3(glm::cross(b, c) / det, glm::cross(c, a) / det, glm::cross(a, b) / det);
}

double maxAbs(const glm::dmat3& m) {
  double r = 0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r = std::max(r, std::fabs(m[c][k]));
  return r;
}

void expectNormalMatrix(const Ex02Table& ex02, const Mat4& mv, const glm::dmat3& stated,
                        const std::string& why) {
  const glm::dmat3 expected = expectedNormalMatrix(mv);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(expected[c][k], stated[c][k], 1e-6 * maxAbs(stated) + 1e-12) << "test error: " << why;
  const Mat3 got = ex02.normalMatrix(mv);
  // A float inverse of a well-conditioned matrix: a few ulps of its largest element.
  const double tol = kRel * maxAbs(expected);
  bool ok = true;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) ok = ok && std::fabs(got[c][k] - expected[c][k]) <= tol;
  Mat3 shown;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) shown[c][k] = static_cast<float>(expected[c][k]);
  EXPECT_TRUE(ok) << "normalMatrix(" << str(mv) << ") returned " << str(got) << ", expected " << str(shown)
                  << " (within " << str(tol) << " per element) [" << why << "]";
}

Mat4 toMat4(const glm::dmat3& m3, const D3& translation = D3(0.0)) {
  Mat4 m(1.0f);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[c][r] = static_cast<float>(m3[c][r]);
    m[3][r] = static_cast<float>(translation[r]);
  }
  return m;
}

// Rotation by `degrees` about `axis` (Rodrigues), in double.
glm::dmat3 rotation(const D3& axis, double degrees) {
  const D3 u = normalizedOrZero(axis);
  const double t = degrees * kPi / 180.0, c = std::cos(t), s = std::sin(t);
  glm::dmat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double cross = i == j ? 0.0 : (i + 1) % 3 == j ? -u[3 - i - j] : u[3 - i - j];
      // element (row i, column j) = c delta_ij + (1 - c) u_i u_j + s [u]x_ij
      r[j][i] = (i == j ? c : 0.0) + (1 - c) * u[i] * u[j] + s * cross;
    }
  return r;
}

glm::dmat3 diag(double x, double y, double z) {
  glm::dmat3 m(0.0);
  m[0][0] = x;
  m[1][1] = y;
  m[2][2] = z;
  return m;
}

EX02_TEST(EX2_10_normalMatrix, IdentityAndTranslation) {
  expectNormalMatrix(ex02, Mat4(1.0f), diag(1, 1, 1), "identity");
  expectNormalMatrix(ex02, toMat4(diag(1, 1, 1), {3, -4, 100}), diag(1, 1, 1), "a translation is ignored");
  Mat4 projective = toMat4(diag(1, 1, 1), {1, 2, 3});
  projective[0][3] = 0.5f;
  projective[2][3] = -1;
  projective[3][3] = 7;
  expectNormalMatrix(ex02, projective, diag(1, 1, 1),
                     "the fourth row is ignored: only the upper-left 3x3 counts");
}

EX02_TEST(EX2_10_normalMatrix, RotationIsItself) {
  for (const auto& [axis, degrees] :
       {std::pair{D3(0, 0, 1), 90.0}, std::pair{D3(1, 2, 3), 37.0}, std::pair{D3(-1, 0.5, 0.25), 200.0}}) {
    const Mat4 mv = toMat4(rotation(axis, degrees), {1, -2, -5});
    glm::dmat3 r;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) r[c][k] = mv[c][k];  // the float rotation
    expectNormalMatrix(ex02, mv, r,
                       "a rotation's inverse transpose is the rotation (" + str(degrees) + " degrees)");
  }
}

EX02_TEST(EX2_10_normalMatrix, Scales) {
  expectNormalMatrix(ex02, toMat4(diag(2, 2, 2)), diag(0.5, 0.5, 0.5), "uniform scale 2: (1/2) I");
  expectNormalMatrix(ex02, toMat4(diag(0.001, 0.001, 0.001)), diag(1000, 1000, 1000),
                     "uniform scale 1e-3: 1e3 I");
  expectNormalMatrix(ex02, toMat4(diag(2, 0.5, 1), {5, 5, 5}), diag(0.5, 2, 1),
                     "non-uniform scale diag(2, 0.5, 1): diag(0.5, 2, 1), not the scale itself");
  expectNormalMatrix(ex02, toMat4(diag(-1, 1, 1)), diag(-1, 1, 1), "a mirror is its own inverse transpose");
}

EX02_TEST(EX2_10_normalMatrix, GeneralMatrix) {
  glm::dmat3 shear = diag(1, 1, 1);
  shear[1][0] = 0.75;  // x += 0.75 y
  const glm::dmat3 m = rotation({0.3, -1, 0.2}, 63) * diag(3, 0.25, 1.5) * shear;
  const Mat4 mv = toMat4(m, {0.5, 0.25, -10});
  expectNormalMatrix(ex02, mv, expectedNormalMatrix(mv), "rotation x non-uniform scale x shear");
}

// The point of the normal matrix: normals stay perpendicular to the surface.
EX02_TEST(EX2_10_normalMatrix, KeepsNormalsPerpendicular) {
  const glm::dmat3 m = rotation({1, 1, 0}, 50) * diag(3, 0.2, 1.7);
  const Mat4 mv = toMat4(m, {2, 0, -6});
  const Mat3 n = ex02.normalMatrix(mv), m3(mv);
  int failures = 0;
  for (int i = 0; i < 200 && failures < 5; ++i) {
    const Vec3 normal = randomUnit();
    const D3 across = glm::cross(dbl(normal), dbl(randomUnit()));
    if (glm::length(across) < 0.1) continue;
    const D3 tangent_d = normalizedOrZero(across);
    const Vec3 tangent = toFloat(tangent_d);
    const D3 t = dbl(m3 * tangent), nn = dbl(n * normal);
    const double cosine = glm::dot(t, nn) / (glm::length(t) * glm::length(nn));
    const bool ok = std::fabs(cosine) <= 1e-5;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << "normalMatrix(" << str(mv) << ") = " << str(n) << ": the tangent " << str(tangent)
                    << " maps to " << str(t) << " and the normal " << str(normal) << " to " << str(nn)
                    << ", at cos " << str(cosine) << " to each other, expected perpendicular (|cos| <= 1e-5)";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

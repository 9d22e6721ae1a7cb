// Shared by the unit tests of exercise 02's math track (EX2.1-EX2.10, EX2.16), one
// file per function in this folder, built into one program, ex02_unit_tests.
// They run against the module named by SHADELAB_IMPL (a path), by default
// SHADELAB_UNIT_IMPL (the solutions, or the exercises in a student kit). Every
// function is called through the module's table, exactly as the grader calls it.
//
// A stub that throws NotImplemented fails its tests with "EX2.n name is not
// implemented"; it never aborts the run. Expected values are computed here, in
// double precision, from the contracts in shadelab/api/ex02_lighting.h, never
// by calling a reference. Where GL 2.1 and Mesa disagree, the test says which
// behaviour it checks (the contract's, which is the GL specification's).
//
// Tolerances. The module computes in float32 and the expectations in double:
//  * a plain formula (a handful of float operations on values of size ~1) is
//    off by a few float ulps, so results must agree within 1e-5 relative
//    (the budget of docs/gl-numerics.md §5.7);
//  * a dot product of float unit vectors (after a float normalize) is off by
//    up to kBaseError absolute, and x^s multiplies that error by s x^(s-1):
//    powers get powTolerance(), which grows with the shininess (§2.4, §5.6);
//  * gates (n.l <= 0, the spot cone, l + v = 0) are tested only with inputs
//    that are exact in float, or at least 1e-4 away from the threshold (§5.5).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "unit_support.h"

namespace shadelab::lighting_test {

using Limits = std::numeric_limits<float>;
using ex02::SpecularModel;
using ex02::SurfacePoint;
using D3 = glm::dvec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRel = 1e-5;        // relative tolerance of a float32 formula (see the top)
inline constexpr double kBaseError = 5e-7;  // absolute error of a float dot of unit vectors (~4 ulps at 1)
inline constexpr double kVectorTol = 2e-6;  // per component, for unit-size float vector results

// ---- the module under test (unit_support.h) ---------------------------------

// Reseeded before every test (runGuarded), so a test sees the same inputs
// whether it runs alone (as under ctest) or with the others.
inline constexpr std::uint32_t kSeed = 20240502u;
inline std::mt19937& rng() {
  static std::mt19937 generator(kSeed);
  return generator;
}
inline void reseed() { rng().seed(kSeed); }

// EX02_TEST(EX2_1_reflect, Name) { ... uses `ex02` (const Ex02Table&) ... }
#define EX02_TEST(suite, name) UNIT_TEST(ex02, Ex02Table, reseed(), suite, name)

// ---- how failures name their inputs ------------------------------------------

// 9 significant digits: enough to tell any two floats apart.
inline std::string str(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
  if (x == 0.0) return std::signbit(x) ? "-0" : "0";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}
inline std::string str(float x) { return str(static_cast<double>(x)); }
inline std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
inline std::string str(const Vec4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
inline std::string str(const D3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
inline std::string str(const Mat3& m) {  // row by row
  std::string s = "[";
  for (int r = 0; r < 3; ++r) s += (r ? "; " : "") + str(m[0][r]) + " " + str(m[1][r]) + " " + str(m[2][r]);
  return s + "]";
}
inline std::string str(const Mat4& m) {
  std::string s = "[";
  for (int r = 0; r < 4; ++r)
    s += (r ? "; " : "") + str(m[0][r]) + " " + str(m[1][r]) + " " + str(m[2][r]) + " " + str(m[3][r]);
  return s + "]";
}
inline std::string str(const Material& m) {
  return "material{ambient " + str(m.ambient) + ", diffuse " + str(m.diffuse) + ", specular " +
         str(m.specular) + ", emission " + str(m.emission) + ", shininess " + str(m.shininess) + "}";
}
inline std::string str(const Light& l) {
  return "light{position " + str(l.position) + ", ambient " + str(l.ambient) + ", diffuse " + str(l.diffuse) +
         ", specular " + str(l.specular) + ", spot_direction " + str(l.spot_direction) + ", spot_exponent " +
         str(l.spot_exponent) + ", spot_cutoff " + str(l.spot_cutoff) + ", attenuation (" +
         str(l.constant_attenuation) + ", " + str(l.linear_attenuation) + ", " +
         str(l.quadratic_attenuation) + ")}";
}
inline std::string str(const LightModel& m) {
  return std::string("model{ambient ") + str(m.ambient) + ", local_viewer " +
         (m.local_viewer ? "true" : "false") + ", two_side " + (m.two_side ? "true" : "false") + "}";
}
inline std::string str(const SurfacePoint& p) {
  return "point{position " + str(p.position) + ", normal " + str(p.normal) + ", " +
         (p.front_facing ? "front-facing" : "back-facing") + "}";
}
inline const char* str(SpecularModel m) { return m == SpecularModel::Blinn ? "Blinn" : "Phong"; }

// got must lie within tol of expected (tol = 0: exactly); NaN never does.
inline void expectClose(float got, double expected, double tol, const std::string& call,
                        const std::string& why) {
  EXPECT_TRUE(std::fabs(static_cast<double>(got) - expected) <= tol)
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + ")" : " exactly") << " [" << why << "]";
}

inline void expectVecClose(const Vec3& got, const D3& expected, double tol, const std::string& call,
                           const std::string& why) {
  const bool ok = std::fabs(got.x - expected.x) <= tol && std::fabs(got.y - expected.y) <= tol &&
                  std::fabs(got.z - expected.z) <= tol;
  EXPECT_TRUE(ok) << call << " returned " << str(got) << ", expected " << str(expected)
                  << (tol > 0 ? " (within " + str(tol) + " per component)" : " exactly") << " [" << why
                  << "]";
}

// ---- the contracts, in double precision --------------------------------------

inline D3 dbl(const Vec3& v) { return D3(v.x, v.y, v.z); }

inline D3 normalizedOrZero(const D3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0 ? v / length : D3(0.0);
}

inline Vec3 toFloat(const D3& v) {
  return Vec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

// x^s for x >= 0 with the contracts' rule pow(0, 0) = 1.
inline double powRule(double x, double s) { return s == 0 ? 1.0 : std::pow(x, s); }

// Absolute tolerance of x^s computed in float32 from a base off by kBaseError:
// 1e-5 relative for the pow itself plus |d(x^s)/dx| * kBaseError (for s < 1,
// where the derivative is unbounded at 0, the concave bound kBaseError^s),
// plus FLT_MIN: below it a float result is a denormal or 0 (0.3^128 = 1e-67).
inline double powTolerance(double x, double s) {
  if (s == 0) return 0;
  const double slope = s >= 1 ? s * std::pow(x, s - 1) * kBaseError : std::pow(kBaseError, s);
  return kRel * powRule(x, s) + slope + static_cast<double>(Limits::min());
}

inline D3 reflectD(const D3& l, const D3& n) { return -l + 2.0 * glm::dot(n, l) * n; }

// The base of a specular power (r.v or n.h, clamped at 0), or `gated` when the
// n.l <= 0 rule makes the term 0.
struct SpecBase {
  bool gated;
  double x;
};

inline SpecBase phongBase(const D3& n, const D3& l, const D3& v) {
  if (!(glm::dot(n, l) > 0)) return {true, 0};
  return {false, std::max(glm::dot(reflectD(l, n), v), 0.0)};
}

inline SpecBase blinnBase(const D3& n, const D3& l, const D3& v) {
  if (!(glm::dot(n, l) > 0)) return {true, 0};
  const D3 h = l + v;
  const double length = std::sqrt(glm::dot(h, h));
  const double nh = length > 0 ? glm::dot(n, h / length) : 0.0;  // l + v = 0: take n.h = 0
  return {false, std::max(nh, 0.0)};
}

inline double specValue(const SpecBase& b, double s) { return b.gated ? 0.0 : powRule(b.x, s); }
inline double specTolerance(const SpecBase& b, double s) { return b.gated ? 0.0 : powTolerance(b.x, s); }

inline double attenuationD(double d, double k0, double k1, double k2) {
  return 1.0 / (k0 + k1 * d + k2 * d * d);
}

inline double cosCutoff(double cutoff_degrees) { return std::cos(cutoff_degrees * kPi / 180.0); }

// The spot factor and its tolerance.
struct Spot {
  double value, tol;
};

inline Spot spotD(const D3& light_to_point, const D3& spot_direction, double exponent,
                  double cutoff_degrees) {
  if (cutoff_degrees == 180) return {1, 0};
  const double c = glm::dot(light_to_point, normalizedOrZero(spot_direction));
  if (!(c >= cosCutoff(cutoff_degrees))) return {0, 0};
  const double base = std::max(c, 0.0);
  return {powRule(base, exponent), powTolerance(base, exponent)};
}

inline std::string vectorsCall(const char* name, const Vec3& a, const char* an, const Vec3& b,
                               const char* bn) {
  return std::string(name) + "(" + an + " = " + str(a) + ", " + bn + " = " + str(b) + ")";
}

// A random unit vector (uniform on the sphere), rounded to float.
inline Vec3 randomUnit() {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const D3 p(u(rng()), u(rng()), u(rng()));
    const double length2 = glm::dot(p, p);
    if (length2 > 0.01 && length2 <= 1.0) return toFloat(p / std::sqrt(length2));
  }
}

// A unit vector in the xz plane at `c` = its z component (exact in float).
inline Vec3 atCosine(float c) {
  return Vec3(static_cast<float>(std::sqrt(1.0 - double(c) * double(c))), 0.0f, c);
}

// ---- shared by the factor tests (EX2.3, EX2.4, EX2.6) -------------------------

// A factor (specular or spot) must match and must never be negative.
// `exact_zero`: an expected 0 must be exactly 0 (the cases built to be exact
// in float: a gate, a clamped negative base).
inline void expectFactor(float got, double expected, double tol, bool exact_zero, const std::string& call,
                         const std::string& why) {
  expectClose(got, expected, exact_zero && expected == 0 ? 0.0 : tol, call, why);
  EXPECT_FALSE(got < 0.0f) << call << " returned " << str(got) << ": a negative factor [" << why << "]";
}

inline const Vec3 kZ{0, 0, 1};

}  // namespace shadelab::lighting_test

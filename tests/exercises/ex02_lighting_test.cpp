// Unit tests of exercise 02's math track (EX2.1-EX2.10), run against the module
// named by SHADELAB_IMPL (a path), by default SHADELAB_UNIT_IMPL (the solutions,
// or the exercises in a student kit). Every function is called through the
// module's table, exactly as the grader calls it.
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
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "unit_support.h"

namespace shadelab {
namespace {

using Limits = std::numeric_limits<float>;
using ex02::SpecularModel;
using ex02::SurfacePoint;
using D3 = glm::dvec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-5;        // relative tolerance of a float32 formula (see the top)
constexpr double kBaseError = 5e-7;  // absolute error of a float dot of unit vectors (~4 ulps at 1)
constexpr double kVectorTol = 2e-6;  // per component, for unit-size float vector results

// ---- the module under test (unit_support.h) ---------------------------------

std::mt19937& rng();
void reseed();

// EX02_TEST(EX2_1_reflect, Name) { ... uses `ex02` (const Ex02Table&) ... }
#define EX02_TEST(suite, name)                                              \
  void suite##_##name##_Body(const Ex02Table& ex02);                        \
  TEST(suite, name) {                                                       \
    reseed();                                                               \
    unit::runGuarded(#suite, &unit::Loaded::ex02, suite##_##name##_Body); \
  }                                                                         \
  void suite##_##name##_Body(const Ex02Table& ex02)

// ---- how failures name their inputs ------------------------------------------

// 9 significant digits: enough to tell any two floats apart.
std::string str(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
  if (x == 0.0) return std::signbit(x) ? "-0" : "0";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}
std::string str(float x) { return str(static_cast<double>(x)); }
std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
std::string str(const Vec4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
std::string str(const D3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
std::string str(const Mat3& m) {  // row by row
  std::string s = "[";
  for (int r = 0; r < 3; ++r) s += (r ? "; " : "") + str(m[0][r]) + " " + str(m[1][r]) + " " + str(m[2][r]);
  return s + "]";
}
std::string str(const Mat4& m) {
  std::string s = "[";
  for (int r = 0; r < 4; ++r)
    s += (r ? "; " : "") + str(m[0][r]) + " " + str(m[1][r]) + " " + str(m[2][r]) + " " + str(m[3][r]);
  return s + "]";
}
std::string str(const Material& m) {
  return "material{ambient " + str(m.ambient) + ", diffuse " + str(m.diffuse) + ", specular " +
         str(m.specular) + ", emission " + str(m.emission) + ", shininess " + str(m.shininess) + "}";
}
std::string str(const Light& l) {
  return "light{position " + str(l.position) + ", ambient " + str(l.ambient) + ", diffuse " + str(l.diffuse) +
         ", specular " + str(l.specular) + ", spot_direction " + str(l.spot_direction) + ", spot_exponent " +
         str(l.spot_exponent) + ", spot_cutoff " + str(l.spot_cutoff) + ", attenuation (" +
         str(l.constant_attenuation) + ", " + str(l.linear_attenuation) + ", " +
         str(l.quadratic_attenuation) + ")}";
}
std::string str(const LightModel& m) {
  return std::string("model{ambient ") + str(m.ambient) + ", local_viewer " +
         (m.local_viewer ? "true" : "false") + ", two_side " + (m.two_side ? "true" : "false") + "}";
}
std::string str(const SurfacePoint& p) {
  return "point{position " + str(p.position) + ", normal " + str(p.normal) + ", " +
         (p.front_facing ? "front-facing" : "back-facing") + "}";
}
const char* str(SpecularModel m) { return m == SpecularModel::Blinn ? "Blinn" : "Phong"; }

// got must lie within tol of expected (tol = 0: exactly); NaN never does.
void expectClose(float got, double expected, double tol, const std::string& call, const std::string& why) {
  EXPECT_TRUE(std::fabs(static_cast<double>(got) - expected) <= tol)
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + ")" : " exactly") << " [" << why << "]";
}

void expectVecClose(const Vec3& got, const D3& expected, double tol, const std::string& call,
                    const std::string& why) {
  const bool ok = std::fabs(got.x - expected.x) <= tol && std::fabs(got.y - expected.y) <= tol &&
                  std::fabs(got.z - expected.z) <= tol;
  EXPECT_TRUE(ok) << call << " returned " << str(got) << ", expected " << str(expected)
                  << (tol > 0 ? " (within " + str(tol) + " per component)" : " exactly") << " [" << why
                  << "]";
}

// ---- the contracts, in double precision --------------------------------------

D3 dbl(const Vec3& v) { return D3(v.x, v.y, v.z); }

D3 normalizedOrZero(const D3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0 ? v / length : D3(0.0);
}

Vec3 toFloat(const D3& v) {
  return Vec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

// x^s for x >= 0 with the contracts' rule pow(0, 0) = 1.
double powRule(double x, double s) { return s == 0 ? 1.0 : std::pow(x, s); }

// Absolute tolerance of x^s computed in float32 from a base off by kBaseError:
// 1e-5 relative for the pow itself plus |d(x^s)/dx| * kBaseError (for s < 1,
// where the derivative is unbounded at 0, the concave bound kBaseError^s),
// plus FLT_MIN: below it a float result is a denormal or 0 (0.3^128 = 1e-67).
double powTolerance(double x, double s) {
  if (s == 0) return 0;
  const double slope = s >= 1 ? s * std::pow(x, s - 1) * kBaseError : std::pow(kBaseError, s);
  return kRel * powRule(x, s) + slope + static_cast<double>(Limits::min());
}

D3 reflectD(const D3& l, const D3& n) { return -l + 2.0 * glm::dot(n, l) * n; }

// The base of a specular power (r.v or n.h, clamped at 0), or `gated` when the
// n.l <= 0 rule makes the term 0.
struct SpecBase {
  bool gated;
  double x;
};

SpecBase phongBase(const D3& n, const D3& l, const D3& v) {
  if (!(glm::dot(n, l) > 0)) return {true, 0};
  return {false, std::max(glm::dot(reflectD(l, n), v), 0.0)};
}

SpecBase blinnBase(const D3& n, const D3& l, const D3& v) {
  if (!(glm::dot(n, l) > 0)) return {true, 0};
  const D3 h = l + v;
  const double length = std::sqrt(glm::dot(h, h));
  const double nh = length > 0 ? glm::dot(n, h / length) : 0.0;  // l + v = 0: take n.h = 0
  return {false, std::max(nh, 0.0)};
}

double specValue(const SpecBase& b, double s) { return b.gated ? 0.0 : powRule(b.x, s); }
double specTolerance(const SpecBase& b, double s) { return b.gated ? 0.0 : powTolerance(b.x, s); }

double attenuationD(double d, double k0, double k1, double k2) { return 1.0 / (k0 + k1 * d + k2 * d * d); }

double cosCutoff(double cutoff_degrees) { return std::cos(cutoff_degrees * kPi / 180.0); }

// The spot factor and its tolerance.
struct Spot {
  double value, tol;
};

Spot spotD(const D3& light_to_point, const D3& spot_direction, double exponent, double cutoff_degrees) {
  if (cutoff_degrees == 180) return {1, 0};
  const double c = glm::dot(light_to_point, normalizedOrZero(spot_direction));
  if (!(c >= cosCutoff(cutoff_degrees))) return {0, 0};
  const double base = std::max(c, 0.0);
  return {powRule(base, exponent), powTolerance(base, exponent)};
}

std::string vectorsCall(const char* name, const Vec3& a, const char* an, const Vec3& b, const char* bn) {
  return std::string(name) + "(" + an + " = " + str(a) + ", " + bn + " = " + str(b) + ")";
}
std::string specularCall(const char* name, const Vec3& n, const Vec3& l, const Vec3& v, float s) {
  return std::string(name) + "(n = " + str(n) + ", l = " + str(l) + ", v = " + str(v) +
         ", shininess = " + str(s) + ")";
}

// Reseeded before every test (runGuarded), so a test sees the same inputs
// whether it runs alone (as under ctest) or with the others.
constexpr std::uint32_t kSeed = 20240502u;
std::mt19937& rng() {
  static std::mt19937 generator(kSeed);
  return generator;
}
void reseed() { rng().seed(kSeed); }

// A random unit vector (uniform on the sphere), rounded to float.
Vec3 randomUnit() {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const D3 p(u(rng()), u(rng()), u(rng()));
    const double length2 = glm::dot(p, p);
    if (length2 > 0.01 && length2 <= 1.0) return toFloat(p / std::sqrt(length2));
  }
}

// A unit vector in the xz plane at `c` = its z component (exact in float).
Vec3 atCosine(float c) { return Vec3(static_cast<float>(std::sqrt(1.0 - double(c) * double(c))), 0.0f, c); }

// ---- EX2.1 reflect -------------------------------------------------------------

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

// ---- EX2.2 lambert -------------------------------------------------------------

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

// ---- EX2.3 phongSpecular and EX2.4 blinnSpecular -------------------------------

// A factor (specular or spot) must match and must never be negative.
// `exact_zero`: an expected 0 must be exactly 0 (the cases built to be exact
// in float: a gate, a clamped negative base).
void expectFactor(float got, double expected, double tol, bool exact_zero, const std::string& call,
                  const std::string& why) {
  expectClose(got, expected, exact_zero && expected == 0 ? 0.0 : tol, call, why);
  EXPECT_FALSE(got < 0.0f) << call << " returned " << str(got) << ": a negative factor [" << why << "]";
}

void expectPhong(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s,
                 const std::string& why, bool exact_zero = false) {
  const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
  expectFactor(ex02.phongSpecular(n, l, v, s), specValue(b, s), specTolerance(b, s), exact_zero,
               specularCall("phongSpecular", n, l, v, s), why);
}

void expectBlinn(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s,
                 const std::string& why, bool exact_zero = false) {
  const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
  expectFactor(ex02.blinnSpecular(n, l, v, s), specValue(b, s), specTolerance(b, s), exact_zero,
               specularCall("blinnSpecular", n, l, v, s), why);
}

// The same, for a value this test states by hand: the independent rule must
// agree. A stated 0 must be exactly 0.
void expectPhongIs(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s, double value,
                   const std::string& why) {
  const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
  ASSERT_NEAR(specValue(b, s), value, 1e-6 + 1e-6 * value) << "test error: " << why;
  expectPhong(ex02, n, l, v, s, why, true);
}

void expectBlinnIs(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s, double value,
                   const std::string& why) {
  const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
  ASSERT_NEAR(specValue(b, s), value, 1e-6 + 1e-6 * value) << "test error: " << why;
  expectBlinn(ex02, n, l, v, s, why, true);
}

const float kShininesses[] = {0, 1, 2, 3, 7.5f, 10, 50, 100.25f, 128};

const Vec3 kZ{0, 0, 1};

EX02_TEST(EX2_3_phongSpecular, HeadOn) {
  for (float s : kShininesses) expectPhongIs(ex02, kZ, kZ, kZ, s, 1, "n = l = v: r.v = 1, 1^s = 1");
}

EX02_TEST(EX2_3_phongSpecular, UsesTheReflectionVector) {
  // r = (-0.6, 0, 0.8), v = +z: r.v = 0.8 (Blinn's n.h would be 0.9487).
  expectPhongIs(ex02, kZ, {0.6f, 0, 0.8f}, kZ, 10, 0.1073741824, "r.v = 0.8, 0.8^10");
  expectPhongIs(ex02, kZ, {0.6f, 0, 0.8f}, {-0.6f, 0, 0.8f}, 10, 1, "v = r: r.v = 1");
}

EX02_TEST(EX2_3_phongSpecular, Shininess128) {
  // n = l = +z, so r = +z and r.v = v.z exactly.
  expectPhongIs(ex02, kZ, kZ, atCosine(0.99f), 128, 0.276252, "r.v = 0.99: 0.99^128 = 0.2763");
  expectPhongIs(ex02, kZ, kZ, atCosine(0.999f), 128, 0.879798, "r.v = 0.999: 0.999^128 = 0.8798");
  expectPhongIs(ex02, kZ, kZ, atCosine(0.5f), 128, std::pow(0.5, 128), "r.v = 0.5: 2^-128, a float denormal");
}

EX02_TEST(EX2_3_phongSpecular, ShininessZeroIsOneWhereverLit) {
  // pow(0, 0) counts as 1: with shininess 0 the factor is 1 whenever n.l > 0,
  // even where r.v <= 0 and max(r.v, 0) = 0.
  const Vec3 l{0.6f, 0, 0.8f};  // r = (-0.6, 0, 0.8)
  expectPhongIs(ex02, kZ, l, {0.6f, 0, -0.8f}, 0, 1, "n.l = 0.8, r.v = -1, shininess 0: 0^0 = 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 0, 1, "n.l = 1, r.v = 0 exactly, shininess 0: 0^0 = 1");
  expectPhongIs(ex02, kZ, l, {0, 0, 1}, 0, 1, "r.v = 0.8, shininess 0");
}

EX02_TEST(EX2_3_phongSpecular, ZeroWhenNlIsNotPositive) {
  // v = r throughout, so without the n.l <= 0 rule the factor would be 1.
  for (float s : {0.0f, 1.0f, 128.0f}) {
    expectPhongIs(ex02, kZ, {1, 0, 0}, {-1, 0, 0}, s, 0,
                  "n.l = 0 exactly (grazing), v = r: the n.l <= 0 rule gives 0");
    expectPhongIs(ex02, kZ, {1, 0, -1e-7f}, {-1, 0, -1e-7f}, s, 0, "n.l = -1e-7, v = r: 0");
    expectPhongIs(ex02, kZ, {0.8f, 0, -0.6f}, {-0.8f, 0, -0.6f}, s, 0, "n.l = -0.6 (light behind), v = r: 0");
    expectPhongIs(ex02, kZ, {0, 0, -1}, {0, 0, -1}, s, 0, "l = -n, v = r = -n: 0");
  }
  // n.l = +1e-7 is lit: r = (-1, 0, 1e-7), v = +z gives r.v = 1e-7.
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 0, 1, "n.l = +1e-7 is lit; shininess 0 gives 1");
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 1, double(1e-7f), "n.l = +1e-7, r.v = 1e-7, shininess 1");
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, {-1, 0, 0}, 1, 1, "n.l = +1e-7, v = r");
}

EX02_TEST(EX2_3_phongSpecular, RvAtZeroAndTiny) {
  // n = l = +z: r = +z and r.v = v.z exactly.
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 1, 0, "r.v = 0 exactly, shininess 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 128, 0, "r.v = 0 exactly, shininess 128");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 1e-7f}, 1, double(1e-7f), "r.v = +1e-7, shininess 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 1, 0, "r.v = -1e-7: max(r.v, 0) = 0");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 3, 0, "r.v = -1e-7, odd shininess 3: 0, not -1e-21");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 0, 1, "r.v = -1e-7, shininess 0: 0^0 = 1");
}

EX02_TEST(EX2_3_phongSpecular, NegativeBaseNeverNaNOrNegative) {
  // r.v = -0.5 with n.l > 0: pow(-0.5, s) is negative for odd s and NaN for
  // fractional s; the base must be clamped first.
  for (float s : {1.0f, 3.0f, 5.0f, 127.0f, 0.5f, 2.5f, 100.25f})
    expectPhongIs(ex02, kZ, kZ, {0.8660254f, 0, -0.5f}, s, 0, "r.v = -0.5: max(r.v, 0)^s = 0");
}

EX02_TEST(EX2_3_phongSpecular, MatchesFormula) {
  int failures = 0;
  for (int i = 0; i < 1000 && failures < 10; ++i) {
    const Vec3 n = randomUnit(), l = randomUnit(), v = randomUnit();
    if (std::fabs(glm::dot(dbl(n), dbl(l))) < 1e-3) continue;  // away from the n.l gate
    const float s = kShininesses[i % std::size(kShininesses)];
    const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
    const float got = ex02.phongSpecular(n, l, v, s);
    const bool ok = std::fabs(got - specValue(b, s)) <= specTolerance(b, s) && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << specularCall("phongSpecular", n, l, v, s) << " returned " << str(got) << ", expected "
                    << str(specValue(b, s)) << " (within " << str(specTolerance(b, s)) << ", never negative)";
  }
}

EX02_TEST(EX2_4_blinnSpecular, HeadOn) {
  for (float s : kShininesses) expectBlinnIs(ex02, kZ, kZ, kZ, s, 1, "n = l = v: h = n, 1^s = 1");
}

EX02_TEST(EX2_4_blinnSpecular, UsesTheHalfVector) {
  // h = normalize((0.6, 0, 1.8)): (n.h)^2 = 3.24 / 3.6 = 0.9, so (n.h)^10 = 0.9^5.
  expectBlinnIs(ex02, kZ, {0.6f, 0, 0.8f}, kZ, 10, 0.59049,
                "n.h = sqrt(0.9), not r.v = 0.8: 0.9^5 = 0.59049");
  expectBlinnIs(ex02, kZ, {0.6f, 0, 0.8f}, {-0.6f, 0, 0.8f}, 10, 1, "v = r: h = n");
}

EX02_TEST(EX2_4_blinnSpecular, Shininess128) {
  // l = v = +z: h = +z exactly, so n.h = n.z.
  expectBlinnIs(ex02, atCosine(0.99f), kZ, kZ, 128, 0.276252, "n.h = 0.99: 0.99^128 = 0.2763");
  expectBlinnIs(ex02, atCosine(0.999f), kZ, kZ, 128, 0.879798, "n.h = 0.999: 0.999^128 = 0.8798");
}

EX02_TEST(EX2_4_blinnSpecular, ShininessZeroIsOneWhereverLit) {
  // l = (0.8, 0, 0.6), v = -z: h = normalize((0.8, 0, -0.4)) has n.h < 0 while
  // n.l = 0.6 > 0. pow(0, 0) counts as 1, so shininess 0 gives 1; any other
  // shininess gives 0 (never negative, never NaN).
  const Vec3 l{0.8f, 0, 0.6f}, v{0, 0, -1};
  expectBlinnIs(ex02, kZ, l, v, 0, 1, "n.l = 0.6, n.h = -0.447, shininess 0: 0^0 = 1");
  for (float s : {1.0f, 3.0f, 127.0f, 0.5f, 2.5f, 128.0f})
    expectBlinnIs(ex02, kZ, l, v, s, 0, "n.l = 0.6, n.h = -0.447: max(n.h, 0)^s = 0, never negative or NaN");
}

EX02_TEST(EX2_4_blinnSpecular, NhExactlyZero) {
  // l + v = (1.2, 0, 0): h = +x, n.h = 0 exactly.
  const Vec3 l{0.6f, 0, 0.8f}, v{0.6f, 0, -0.8f};
  expectBlinnIs(ex02, kZ, l, v, 0, 1, "n.l = 0.8, n.h = 0, shininess 0: 0^0 = 1");
  expectBlinnIs(ex02, kZ, l, v, 1, 0, "n.h = 0, shininess 1");
  expectBlinnIs(ex02, kZ, l, v, 128, 0, "n.h = 0, shininess 128");
}

EX02_TEST(EX2_4_blinnSpecular, NhTiny) {
  // l + v = (1.2, 0, +-1.2e-7) (the z sum is exact): n.h = +-1e-7.
  const Vec3 l{0.6f, 0, 0.8f};
  const Vec3 above{0.6f, 0, -0.8f + 1e-7f}, below{0.6f, 0, -0.8f - 1e-7f};
  expectBlinn(ex02, kZ, l, above, 1, "n.h = +1e-7, shininess 1");
  expectBlinnIs(ex02, kZ, l, above, 0, 1, "n.h = +1e-7, shininess 0");
  expectBlinnIs(ex02, kZ, l, below, 1, 0, "n.h = -1e-7: max(n.h, 0) = 0");
  expectBlinnIs(ex02, kZ, l, below, 3, 0, "n.h = -1e-7, odd shininess 3: 0, not negative");
  expectBlinnIs(ex02, kZ, l, below, 0, 1, "n.h = -1e-7, shininess 0: 0^0 = 1");
}

EX02_TEST(EX2_4_blinnSpecular, HalfVectorUndefined) {
  // l + v = 0 exactly, with n.l > 0 (so v points into the surface, n.v < 0:
  // an odd input, but a legal one). The contract: take n.h = 0, so the factor
  // is 0^s: 1 for shininess 0, else 0. normalize(0) would give NaN.
  const Vec3 l{0.6f, 0, 0.8f};
  for (const Vec3& light : {l, kZ}) {
    expectBlinnIs(ex02, kZ, light, -light, 0, 1, "l + v = 0, n.l > 0, shininess 0: n.h taken as 0, 0^0 = 1");
    expectBlinnIs(ex02, kZ, light, -light, 1, 0, "l + v = 0, n.l > 0, shininess 1: n.h taken as 0");
    expectBlinnIs(ex02, kZ, light, -light, 128, 0, "l + v = 0, n.l > 0, shininess 128: n.h taken as 0");
  }
}

EX02_TEST(EX2_4_blinnSpecular, ZeroWhenNlIsNotPositive) {
  // v = +z throughout, so n.h > 0 and without the n.l <= 0 rule the factor would be positive.
  for (float s : {0.0f, 1.0f, 128.0f}) {
    expectBlinnIs(ex02, kZ, {1, 0, 0}, kZ, s, 0,
                  "n.l = 0 exactly (grazing), n.h = 0.707: the n.l <= 0 rule gives 0");
    expectBlinnIs(ex02, kZ, {1, 0, -1e-7f}, kZ, s, 0, "n.l = -1e-7, n.h = 0.707: 0");
    expectBlinnIs(ex02, kZ, {0.8660254f, 0, -0.5f}, kZ, s, 0, "n.l = -0.5 (light behind), n.h > 0: 0");
  }
  expectBlinnIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 0, 1, "n.l = +1e-7 is lit; shininess 0 gives 1");
  expectBlinn(ex02, kZ, {1, 0, 1e-7f}, kZ, 1, "n.l = +1e-7 is lit: n.h = 0.7071");
  expectBlinn(ex02, kZ, {1, 0, 1e-7f}, kZ, 128, "n.l = +1e-7 is lit: (n.h)^128 = 2^-64");
}

EX02_TEST(EX2_4_blinnSpecular, MatchesFormula) {
  int failures = 0;
  for (int i = 0; i < 1000 && failures < 10; ++i) {
    const Vec3 n = randomUnit(), l = randomUnit(), v = randomUnit();
    if (std::fabs(glm::dot(dbl(n), dbl(l))) < 1e-3) continue;  // away from the n.l gate
    if (glm::length(dbl(l) + dbl(v)) < 1e-3) continue;         // and from l + v = 0
    const float s = kShininesses[i % std::size(kShininesses)];
    const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
    const float got = ex02.blinnSpecular(n, l, v, s);
    const bool ok = std::fabs(got - specValue(b, s)) <= specTolerance(b, s) && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << specularCall("blinnSpecular", n, l, v, s) << " returned " << str(got) << ", expected "
                    << str(specValue(b, s)) << " (within " << str(specTolerance(b, s)) << ", never negative)";
  }
}

// ---- EX2.5 distanceAttenuation -------------------------------------------------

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

// ---- EX2.6 spotlightFactor ------------------------------------------------------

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

// ---- EX2.7 shade ------------------------------------------------------------------

struct ShadeExpectation {
  double rgb[3];  // clamped
  double tol[3];
  double alpha;
};

// The contract's lighting model in double. Directional lights must have
// spot_cutoff 180: the contract does not say what light_to_point is for them.
ShadeExpectation expectedShade(const SurfacePoint& p, const Material& m, const std::vector<Light>& lights,
                               const LightModel& model, SpecularModel sm) {
  D3 n = normalizedOrZero(dbl(p.normal));
  if (model.two_side && !p.front_facing) n = -n;
  const D3 position = dbl(p.position);
  const D3 v = model.local_viewer ? normalizedOrZero(-position) : D3(0, 0, 1);
  double c[3], scale[3], extra[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = double(m.emission[k]) + double(m.ambient[k]) * model.ambient[k];
    scale[k] = std::fabs(m.emission[k]) + std::fabs(double(m.ambient[k]) * model.ambient[k]);
    extra[k] = 0;
  }
  for (const Light& light : lights) {
    D3 l;
    double att = 1;
    Spot spot{1, 0};
    if (light.position.w == 0) {
      l = normalizedOrZero(dbl(Vec3(light.position)));
    } else {
      const D3 to_light = dbl(Vec3(light.position)) / double(light.position.w) - position;
      l = normalizedOrZero(to_light);
      att = attenuationD(glm::length(to_light), light.constant_attenuation, light.linear_attenuation,
                         light.quadratic_attenuation);
      spot = spotD(-l, dbl(light.spot_direction), light.spot_exponent, light.spot_cutoff);
    }
    const double diffuse = std::max(glm::dot(n, l), 0.0);
    const SpecBase b = sm == SpecularModel::Blinn ? blinnBase(n, l, v) : phongBase(n, l, v);
    const double spec = specValue(b, m.shininess), spec_tol = specTolerance(b, m.shininess);
    for (int k = 0; k < 3; ++k) {
      const double amb = double(m.ambient[k]) * light.ambient[k];
      const double dif = diffuse * m.diffuse[k] * light.diffuse[k];
      const double spe = spec * m.specular[k] * light.specular[k];
      const double bracket = std::fabs(amb) + std::fabs(dif) + std::fabs(spe);
      c[k] += att * spot.value * (amb + dif + spe);
      scale[k] += att * spot.value * bracket;
      extra[k] += att * (spot.value * (kBaseError * std::fabs(double(m.diffuse[k]) * light.diffuse[k]) +
                                       spec_tol * std::fabs(double(m.specular[k]) * light.specular[k])) +
                         spot.tol * bracket);
    }
  }
  ShadeExpectation e{};
  for (int k = 0; k < 3; ++k) {
    e.rgb[k] = std::clamp(c[k], 0.0, 1.0);
    e.tol[k] = 1e-6 + kRel * scale[k] + extra[k];
  }
  e.alpha = m.diffuse.a;
  return e;
}

std::string shadeCall(const SurfacePoint& p, const Material& m, const std::vector<Light>& lights,
                      const LightModel& model, SpecularModel sm) {
  std::string s = "shade(" + str(p) + ", " + str(m) + ", lights [";
  for (std::size_t i = 0; i < lights.size(); ++i) s += (i ? ", " : "") + str(lights[i]);
  return s + "], " + str(model) + ", " + str(sm) + ")";
}

// Returns whether every channel matched.
bool expectShade(const Ex02Table& ex02, const SurfacePoint& p, const Material& m,
                 const std::vector<Light>& lights, const LightModel& model, SpecularModel sm,
                 const std::string& why) {
  const ShadeExpectation e = expectedShade(p, m, lights, model, sm);
  const Color4 got = ex02.shade(p, m, lights, model, sm);
  bool ok = true;
  static const char* channel = "rgb";
  for (int k = 0; k < 3; ++k) {
    const bool channel_ok = std::fabs(got[k] - e.rgb[k]) <= e.tol[k];
    ok = ok && channel_ok;
    EXPECT_TRUE(channel_ok) << shadeCall(p, m, lights, model, sm) << "." << channel[k] << " returned "
                            << str(got[k]) << ", expected " << str(e.rgb[k]) << " (within " << str(e.tol[k])
                            << "); whole result " << str(got) << " [" << why << "]";
  }
  const bool alpha_ok = got.a == static_cast<float>(e.alpha);
  ok = ok && alpha_ok;
  EXPECT_TRUE(alpha_ok) << shadeCall(p, m, lights, model, sm) << ".a returned " << str(got.a) << ", expected "
                        << str(e.alpha) << " (the material's diffuse alpha) [" << why << "]";
  return ok;
}

// The same, for rgb values this test states by hand.
void expectShadeIs(const Ex02Table& ex02, const SurfacePoint& p, const Material& m,
                   const std::vector<Light>& lights, const LightModel& model, SpecularModel sm, const D3& rgb,
                   const std::string& why) {
  const ShadeExpectation e = expectedShade(p, m, lights, model, sm);
  for (int k = 0; k < 3; ++k)
    ASSERT_NEAR(e.rgb[k], rgb[k], 1e-6) << "test error, channel " << k << ": " << why;
  expectShade(ex02, p, m, lights, model, sm, why);
}

// Building blocks: everything black unless set.
Material blackMaterial() {
  Material m;
  m.ambient = m.diffuse = m.specular = m.emission = {0, 0, 0, 1};
  m.shininess = 0;
  return m;
}
LightModel darkModel() {
  LightModel model;
  model.ambient = {0, 0, 0, 1};
  return model;
}
Light directional(const Vec3& toward) {
  Light l;
  l.position = Vec4(toward, 0);
  return l;
}
Light positional(const Vec3& at) {
  Light l;
  l.position = Vec4(at, 1);
  return l;
}
Color4 grey(float g, float a = 1) { return {g, g, g, a}; }

const SurfacePoint kOrigin{{0, 0, 0}, {0, 0, 1}, true};
constexpr SpecularModel kBlinn = SpecularModel::Blinn, kPhong = SpecularModel::Phong;

EX02_TEST(EX2_7_shade, EmissionAndGlobalAmbientWithoutLights) {
  Material m = blackMaterial();
  m.emission = {0.1f, 0.2f, 0.3f, 1};
  m.ambient = {0.5f, 0.25f, 1, 1};
  m.diffuse = {0.9f, 0.9f, 0.9f, 0.7f};
  m.specular = grey(1);
  LightModel model;
  model.ambient = {0.2f, 0.4f, 0.6f, 1};
  for (SpecularModel sm : {kBlinn, kPhong})
    expectShadeIs(ex02, kOrigin, m, {}, model, sm, {0.2, 0.3, 0.9},
                  "no lights: emission + ambient_m * model ambient = (0.1 + 0.1, 0.2 + 0.1, 0.3 + 0.6)");
}

EX02_TEST(EX2_7_shade, EachTermAlone) {
  const LightModel model = darkModel();
  const Light white = [] {
    Light l = directional({0, 0.6f, 0.8f});
    l.ambient = l.diffuse = l.specular = {0.5f, 0.25f, 1, 1};
    return l;
  }();
  Material m = blackMaterial();
  m.emission = {0.3f, 0.2f, 0.1f, 1};
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.3, 0.2, 0.1}, "emission only");
  m = blackMaterial();
  m.ambient = grey(0.4f);
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.2, 0.1, 0.4},
                "ambient only: ambient_m * ambient_i");
  m = blackMaterial();
  m.diffuse = grey(0.5f);
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.2, 0.1, 0.4},
                "diffuse only: n.l = 0.8, 0.8 * diffuse_m * diffuse_i");
  m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 2;
  // h = normalize((0, 0.6, 1.8)): (n.h)^2 = 3.24 / 3.6 = 0.9.
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.45, 0.225, 0.9},
                "specular only (Blinn): (n.h)^2 = 0.9, times specular_m * specular_i");
}

EX02_TEST(EX2_7_shade, PhongOrBlinnAsAsked) {
  Material m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 10;
  Light light = directional({0.6f, 0, 0.8f});
  light.specular = grey(1);
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, D3(0.59049),
                "Blinn: (n.h)^10 = 0.9^5 = 0.59049");
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kPhong, D3(0.1073741824),
                "Phong: r = (-0.6, 0, 0.8), r.v = 0.8, 0.8^10 = 0.107");
}

EX02_TEST(EX2_7_shade, DirectionalLightIgnoresAttenuation) {
  Material m = blackMaterial();
  m.ambient = grey(0.5f);
  m.diffuse = {0.8f, 0.6f, 0.4f, 1};
  m.emission = {0.05f, 0.1f, 0.15f, 1};
  LightModel model;
  model.ambient = grey(0.2f);
  Light light = directional({0, 0, 2});  // not unit: normalized
  light.ambient = grey(0.8f);
  light.diffuse = grey(0.5f);
  light.constant_attenuation = 4;
  light.linear_attenuation = 3;
  light.quadratic_attenuation = 2;
  expectShadeIs(ex02, kOrigin, m, {light}, model, kBlinn, {0.95, 0.9, 0.85},
                "directional light (w = 0): attenuation 1 whatever k0, k1, k2");
}

EX02_TEST(EX2_7_shade, PositionalLightAttenuatesItsAmbientToo) {
  // d = 2, k = (1, 0, 1): att = 1/5. It scales the light's ambient and diffuse
  // terms, not the emission or the global ambient.
  Material m = blackMaterial();
  m.ambient = grey(0.5f);
  m.diffuse = {0.8f, 0.6f, 0.4f, 1};
  m.emission = {0.05f, 0.1f, 0.15f, 1};
  LightModel model;
  model.ambient = grey(0.2f);
  Light light = positional({0, 0, 2});
  light.ambient = grey(0.8f);
  light.diffuse = grey(0.5f);
  light.quadratic_attenuation = 1;
  expectShadeIs(ex02, kOrigin, m, {light}, model, kBlinn, {0.31, 0.34, 0.37},
                "emission + 0.1 + (0.4 ambient + diffuse) / 5");
  Light homogeneous = light;
  homogeneous.position = {0, 0, 4, 2};
  expectShadeIs(ex02, kOrigin, m, {homogeneous}, model, kBlinn, {0.31, 0.34, 0.37},
                "light position (0, 0, 4, 2) is the point (0, 0, 2)");
  const SurfacePoint away{{0, 0, 0}, {0, 0, -1}, true};
  expectShadeIs(ex02, away, m, {light}, model, kBlinn, {0.23, 0.28, 0.33},
                "normal away from the light: only the attenuated ambient 0.4 / 5 = 0.08 remains");
  Light direct = light;
  direct.quadratic_attenuation = 0;
  expectShadeIs(ex02, kOrigin, m, {direct}, model, kBlinn, {0.95, 0.9, 0.85},
                "k = (1, 0, 0): no attenuation");
}

EX02_TEST(EX2_7_shade, LightAtTheSurface) {
  // d = 0 with k0 = 2: att = 1/2, so the light's ambient term is 0.2 * 0.6 / 2 =
  // 0.06. The direction to the light is undefined there, so any diffuse or
  // specular in [0, 1] is accepted, but no NaN and nothing below the ambient part.
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = grey(0.5f);
  m.specular = grey(0.5f);
  m.shininess = 5;
  Light light = positional({1, 2, -3});
  light.ambient = grey(0.6f);
  light.diffuse = light.specular = grey(1);
  light.constant_attenuation = 2;
  light.quadratic_attenuation = 1;
  const SurfacePoint p{{1, 2, -3}, {0, 0, 1}, true};
  for (SpecularModel sm : {kBlinn, kPhong}) {
    const Color4 got = ex02.shade(p, m, {light}, darkModel(), sm);
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(got[k] >= 0.06f - 1e-6f && got[k] <= 1.0f)
          << shadeCall(p, m, {light}, darkModel(), sm) << " returned " << str(got)
          << ", expected each rgb component in [0.06, 1] (the attenuated ambient, no NaN) [light at the "
             "surface]";
  }
}

EX02_TEST(EX2_7_shade, SpotMultipliesEveryTermOfItsLight) {
  // Light at the origin pointing down -z; the point (3, 0, -4) is at distance 5,
  // light_to_point = (0.6, 0, -0.8), so c = 0.8 (36.9 degrees off the axis).
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = grey(0.5f);
  Light spot = positional({0, 0, 0});
  spot.ambient = grey(0.5f);
  spot.diffuse = grey(1);
  spot.spot_direction = {0, 0, -5};  // any length
  spot.spot_exponent = 2;
  const SurfacePoint p{{3, 0, -4}, {0, 0, 1}, true};  // n.l = 0.8
  spot.spot_cutoff = 45;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0.32),
                "inside cutoff 45: 0.8^2 (0.1 + 0.4) = 0.32");
  spot.spot_cutoff = 30;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0),
                "outside cutoff 30: 0, the light's ambient too");
  spot.spot_cutoff = 180;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0.5), "cutoff 180: no spot");
}

EX02_TEST(EX2_7_shade, ClampsEachComponent) {
  Material m = blackMaterial();
  m.diffuse = grey(1);
  m.emission = {0, 0.5f, 0, 1};
  Light light = directional({0, 0, 1});
  light.diffuse = {100, -10, 0.25f, 1};
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, {1, 0, 0.25},
                "diffuse 100 clamps to 1; 0.5 - 10 clamps to 0; 0.25 stays");
  light.diffuse = grey(1e30f);
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, {1, 1, 1}, "a 1e30 light clamps to 1");
}

EX02_TEST(EX2_7_shade, AlphaIsTheDiffuseAlpha) {
  Material m = blackMaterial();
  m.ambient = grey(0.5f, 0.5f);
  m.emission = grey(0.1f, 0.9f);
  m.specular = grey(0.5f, 0.3f);
  Light light = directional({0, 0, 1});
  light.ambient = grey(0.2f, 0.1f);
  light.diffuse = grey(0.2f, 0.6f);
  for (float alpha : {0.25f, 0.0f, 1.0f}) {
    m.diffuse = grey(0.5f, alpha);
    expectShade(ex02, kOrigin, m, {light}, LightModel{}, kBlinn, "alpha = diffuse alpha " + str(alpha));
    expectShade(ex02, kOrigin, m, {}, LightModel{}, kPhong, "no lights, alpha = diffuse alpha " + str(alpha));
  }
}

EX02_TEST(EX2_7_shade, ZeroNormalGivesOnlyAmbientAndEmission) {
  // Shininess 0 would make the specular 1 wherever lit: it must still be 0.
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = m.specular = grey(1);
  m.emission = {0.1f, 0, 0, 1};
  LightModel model;
  model.ambient = grey(0.5f);
  Light sun = directional({0, 0, 1});
  sun.ambient = grey(0.25f);
  sun.diffuse = sun.specular = grey(1);
  Light lamp = positional({0, 0, 3});
  lamp.ambient = grey(1);
  lamp.diffuse = lamp.specular = grey(1);
  lamp.quadratic_attenuation = 1;  // att = 1 / 10
  const SurfacePoint zero{{0, 0, 0}, {0, 0, 0}, true};
  for (SpecularModel sm : {kBlinn, kPhong}) {
    expectShadeIs(ex02, zero, m, {sun, lamp}, model, sm, {0.27, 0.17, 0.17},
                  "zero normal: emission + 0.1 + 0.05 + 0.1 * 0.2, no diffuse, no specular, no NaN");
    LightModel two = model;
    two.two_side = true;
    const SurfacePoint back{{0, 0, 0}, {0, 0, 0}, false};
    expectShadeIs(ex02, back, m, {sun, lamp}, two, sm, {0.27, 0.17, 0.17},
                  "zero normal, two-sided back face");
  }
}

EX02_TEST(EX2_7_shade, NormalOfAnyLength) {
  // (1, 2, 2) has length 3 exactly; it must light like (1, 2, 2) / 3.
  Material m = blackMaterial();
  m.diffuse = grey(0.8f);
  m.specular = grey(0.5f);
  m.shininess = 20;
  Light light = directional({0.2f, 0.4f, 0.9f});
  light.diffuse = light.specular = grey(1);
  const SurfacePoint unit{{0.5f, -0.25f, -3}, toFloat(normalizedOrZero({1, 2, 2})), true};
  for (float length : {3.0f, 1e-3f, 1e3f}) {
    const SurfacePoint p{unit.position, toFloat(D3(1, 2, 2) * (double(length) / 3.0)), true};
    for (SpecularModel sm : {kBlinn, kPhong}) {
      LightModel model = darkModel();
      for (bool local : {false, true}) {
        model.local_viewer = local;
        expectShade(ex02, p, m, {light}, model, sm, "normal of length " + str(length));
        const Color4 a = ex02.shade(p, m, {light}, model, sm), b = ex02.shade(unit, m, {light}, model, sm);
        const ShadeExpectation e = expectedShade(unit, m, {light}, model, sm);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(a[k], b[k], 2 * e.tol[k])
              << shadeCall(p, m, {light}, model, sm) << " returned " << str(a) << " but the unit normal "
              << str(unit.normal) << " gives " << str(b) << ": the normal must be normalized";
      }
    }
  }
}

EX02_TEST(EX2_7_shade, TwoSidedLighting) {
  // The light comes from behind the surface (n = +z, l = (0, 0.6, -0.8)).
  Material m = blackMaterial();
  m.diffuse = grey(0.5f);
  m.specular = grey(1);
  m.shininess = 1;
  Light behind = directional({0, 0.6f, -0.8f});
  behind.diffuse = behind.specular = grey(1);
  LightModel one = darkModel(), two = darkModel();
  two.two_side = true;
  const SurfacePoint back{{0, 0, -2}, {0, 0, 1}, false}, front{{0, 0, -2}, {0, 0, 1}, true};
  // With -n: n.l = 0.8; h = normalize((0, 0.6, 0.2)) has (-n).h < 0, so no specular (Blinn).
  expectShadeIs(ex02, back, m, {behind}, two, kBlinn, D3(0.4),
                "two-sided, back face: lit with -n, 0.8 * 0.5");
  expectShade(ex02, back, m, {behind}, two, kPhong, "two-sided, back face: lit with -n (Phong)");
  expectShadeIs(ex02, back, m, {behind}, one, kBlinn, D3(0), "one-sided, back face: +n, n.l < 0, dark");
  expectShadeIs(ex02, front, m, {behind}, two, kBlinn, D3(0), "two-sided, front face: +n, n.l < 0, dark");
  Light ahead = directional({0, 0.6f, 0.8f});
  ahead.diffuse = ahead.specular = grey(1);
  expectShadeIs(ex02, back, m, {ahead}, two, kBlinn, D3(0), "two-sided, back face, light in front: -n, dark");
  expectShade(ex02, back, m, {ahead}, one, kBlinn, "one-sided, back face, light in front: +n, lit");
  expectShade(ex02, back, m, {ahead}, one, kPhong, "one-sided, back face, light in front: +n, lit (Phong)");
}

EX02_TEST(EX2_7_shade, LocalOrInfiniteViewer) {
  // Point (3, 0, -4): the local viewer direction is (-0.6, 0, 0.8), the
  // infinite one (0, 0, 1). n = l = +z.
  Material m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 20;
  Light light = directional({0, 0, 1});
  light.specular = grey(1);
  const SurfacePoint p{{3, 0, -4}, {0, 0, 1}, true};
  LightModel infinite = darkModel(), local = darkModel();
  local.local_viewer = true;
  expectShadeIs(ex02, p, m, {light}, infinite, kBlinn, D3(1), "infinite viewer: h = n, 1^20");
  expectShadeIs(ex02, p, m, {light}, local, kBlinn, D3(std::pow(0.9, 10)),
                "local viewer: (n.h)^2 = 0.9, 0.9^10 = 0.349");
  expectShadeIs(ex02, p, m, {light}, infinite, kPhong, D3(1), "infinite viewer: r = v, 1");
  expectShadeIs(ex02, p, m, {light}, local, kPhong, D3(std::pow(0.8, 20)), "local viewer: r.v = 0.8, 0.8^20");
}

EX02_TEST(EX2_7_shade, EightLightsSum) {
  Material m = blackMaterial();
  m.diffuse = grey(1);
  std::vector<Light> lights;
  for (int i = 0; i < 8; ++i) {
    Light l = directional({0, 0, 1});
    l.diffuse = {0.1f, 0.05f, 0.02f, 1};
    lights.push_back(l);
  }
  expectShadeIs(ex02, kOrigin, m, lights, darkModel(), kBlinn, {0.8, 0.4, 0.16},
                "8 equal lights: 8 x (0.1, 0.05, 0.02)");
  lights[7].diffuse = {0.2f, 0, 0, 1};
  expectShadeIs(ex02, kOrigin, m, lights, darkModel(), kBlinn, {0.9, 0.35, 0.14}, "the 8th light counts");
  // Mixed kinds.
  Material mixed = blackMaterial();
  mixed.ambient = grey(0.1f);
  mixed.diffuse = {0.3f, 0.2f, 0.1f, 0.5f};
  mixed.specular = grey(0.2f);
  mixed.shininess = 16;
  std::vector<Light> kinds;
  for (int i = 0; i < 8; ++i) {
    const float t = static_cast<float>(i);
    Light l = i % 2 ? positional({t - 3, 2 - t * 0.5f, 1}) : directional({0.2f * t - 0.5f, 0.3f, 1});
    l.ambient = grey(0.05f * t);
    l.diffuse = {0.2f, 0.1f + 0.02f * t, 0.3f, 1};
    l.specular = grey(0.1f);
    if (i % 2) {
      l.linear_attenuation = 0.1f * t;
      l.spot_cutoff = i == 3 ? 60.0f : 180.0f;
      l.spot_direction = {0, 0, -1};
      l.spot_exponent = 3;
    }
    kinds.push_back(l);
  }
  const SurfacePoint p{{0.2f, 0.1f, -2}, {0.1f, 0.2f, 1}, true};
  LightModel model;
  for (SpecularModel sm : {kBlinn, kPhong}) {
    expectShade(ex02, p, mixed, kinds, model, sm, "8 mixed lights");
    model.local_viewer = true;
    expectShade(ex02, p, mixed, kinds, model, sm, "8 mixed lights, local viewer");
  }
}

// Random scenes against the double-precision model, kept 1e-3 away from every
// threshold (n.l = 0, the spot edge, l + v = 0) and the light off the surface.
EX02_TEST(EX2_7_shade, MatchesModelOnRandomScenes) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-5.0f, 5.0f), depth(-10.0f, -1.0f);
  const float shininess[] = {0, 1, 5, 10, 32.5f, 64, 128};
  const float cutoffs[] = {15, 45, 80, 90};
  auto color = [&] { return Color4(unit(rng()), unit(rng()), unit(rng()), unit(rng())); };
  int failures = 0, cases = 0;
  for (int attempt = 0; cases < 400 && attempt < 5000 && failures < 10; ++attempt) {
    Material m;
    m.ambient = color() * 0.5f;
    m.diffuse = color();
    m.specular = color();
    m.emission = color() * 0.2f;
    m.shininess = shininess[attempt % std::size(shininess)];
    LightModel model;
    model.ambient = color() * 0.3f;
    model.local_viewer = attempt % 3 == 0;
    model.two_side = attempt % 4 == 0;
    const SpecularModel sm = attempt % 2 ? kBlinn : kPhong;
    const SurfacePoint p{{coord(rng()) * 0.5f, coord(rng()) * 0.5f, depth(rng())},
                         randomUnit() * (0.1f + 3.0f * unit(rng())),
                         attempt % 5 != 0};
    D3 n = normalizedOrZero(dbl(p.normal));
    if (model.two_side && !p.front_facing) n = -n;
    const D3 v = model.local_viewer ? normalizedOrZero(-dbl(p.position)) : D3(0, 0, 1);
    std::vector<Light> lights(1 + attempt % 8);
    bool near_threshold = false;
    for (Light& l : lights) {
      l.ambient = color() * 0.3f;
      l.diffuse = color() * 0.6f;
      l.specular = color() * 0.6f;
      D3 to_light;
      if (unit(rng()) < 0.4f) {
        l.position = Vec4(randomUnit() * (0.5f + unit(rng())), 0);
        to_light = dbl(Vec3(l.position));
      } else {
        l.position = Vec4(coord(rng()), coord(rng()), coord(rng()), unit(rng()) < 0.2f ? 2.0f : 1.0f);
        l.constant_attenuation = unit(rng()) < 0.3f ? 0.0f : 0.5f + unit(rng());
        l.linear_attenuation = unit(rng()) * 0.3f;
        l.quadratic_attenuation = unit(rng()) * 0.1f + (l.constant_attenuation == 0 ? 0.05f : 0.0f);
        to_light = dbl(Vec3(l.position)) / double(l.position.w) - dbl(p.position);
        if (glm::length(to_light) < 1e-2) near_threshold = true;
        if (unit(rng()) < 0.5f) {
          l.spot_cutoff = cutoffs[attempt % std::size(cutoffs)];
          l.spot_exponent = unit(rng()) < 0.3f ? 0.0f : 30.0f * unit(rng());
          l.spot_direction =
              toFloat(normalizedOrZero(dbl(p.position) - dbl(Vec3(l.position)) / double(l.position.w)) +
                      dbl(randomUnit()) * 0.5) *
              (0.5f + unit(rng()));
          const double c = glm::dot(-normalizedOrZero(to_light), normalizedOrZero(dbl(l.spot_direction)));
          if (std::fabs(c - cosCutoff(l.spot_cutoff)) < 1e-3) near_threshold = true;
        }
      }
      const D3 ld = normalizedOrZero(to_light);
      if (std::fabs(glm::dot(n, ld)) < 1e-3 || glm::length(ld + v) < 1e-3) near_threshold = true;
    }
    if (near_threshold) continue;
    ++cases;
    if (!expectShade(ex02, p, m, lights, model, sm, "random scene " + std::to_string(attempt))) ++failures;
  }
  EXPECT_GE(cases, 200) << "test error: too few random scenes away from the thresholds";
}

// ---- EX2.8 faceNormal --------------------------------------------------------------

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

// ---- EX2.9 smoothNormals -----------------------------------------------------------

std::string meshText(const Mesh& mesh) {
  std::string s = "mesh{positions [";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) s += (i ? ", " : "") + str(mesh.positions[i]);
  s += "], indices [";
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) s += (i ? " " : "") + std::to_string(mesh.indices[i]);
  return s + "]}";
}

// Per vertex: the normalized sum of the unnormalized face normals of its triangles.
std::vector<D3> expectedSmooth(const Mesh& mesh) {
  std::vector<D3> sums(mesh.positions.size(), D3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const D3 p0 = dbl(mesh.positions[i0]);
    const D3 face = glm::cross(dbl(mesh.positions[i1]) - p0, dbl(mesh.positions[i2]) - p0);
    for (std::uint32_t i : {i0, i1, i2}) sums[i] += face;
  }
  for (D3& s : sums) s = normalizedOrZero(s);
  return sums;
}

void expectSmooth(const Ex02Table& ex02, const Mesh& mesh, const std::vector<D3>& stated,
                  const std::string& why) {
  const std::vector<D3> expected = expectedSmooth(mesh);
  ASSERT_EQ(expected.size(), stated.size()) << "test error: " << why;
  for (std::size_t i = 0; i < stated.size(); ++i)
    ASSERT_LE(glm::length(expected[i] - stated[i]), 1e-9) << "test error, vertex " << i << ": " << why;
  const std::vector<Vec3> got = ex02.smoothNormals(mesh);
  ASSERT_EQ(got.size(), mesh.positions.size())
      << "smoothNormals(" << meshText(mesh) << ") returned " << got.size()
      << " normals, expected one per position, " << mesh.positions.size() << " [" << why << "]";
  for (std::size_t i = 0; i < got.size(); ++i)
    expectVecClose(got[i], expected[i], kVectorTol,
                   "smoothNormals(" + meshText(mesh) + ")[" + std::to_string(i) + "]", why);
}

// A tent: the ridge p0-p1 along y at z = 1, a wide right slope to p2 and a
// steep left slope to p3. Face normals (1, 0, 2) (area sqrt5/2) and (-1, 0, 1)
// (area sqrt2/2): area weighting makes the ridge normal (0, 0, 1) exactly; an
// average of the unit face normals would tilt it to (-0.16, 0, 0.99).
Mesh tent() {
  Mesh mesh;
  mesh.positions = {{0, 0, 1}, {0, 1, 1}, {2, 0, 0}, {-1, 0, 0}, {7, 7, 7}};  // p4 unused
  mesh.indices = {0, 2, 1, 0, 1, 3};
  return mesh;
}

EX02_TEST(EX2_9_smoothNormals, TentIsAreaWeighted) {
  const D3 right = normalizedOrZero({1, 0, 2}), left = normalizedOrZero({-1, 0, 1});
  expectSmooth(
      ex02, tent(), {{0, 0, 1}, {0, 0, 1}, right, left, {0, 0, 0}},
      "tent: the ridge gets normalize((1,0,2) + (-1,0,1)) = (0,0,1), each foot its face's normal, the "
      "unused vertex (0,0,0)");
}

EX02_TEST(EX2_9_smoothNormals, UnusedVerticesAndSize) {
  Mesh mesh = tent();
  mesh.positions.insert(mesh.positions.begin(), Vec3(5, 5, 5));  // a new unused vertex 0
  for (std::uint32_t& i : mesh.indices) ++i;
  mesh.positions.push_back({1, 2, 3});
  const D3 right = normalizedOrZero({1, 0, 2}), left = normalizedOrZero({-1, 0, 1});
  expectSmooth(ex02, mesh, {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, right, left, {0, 0, 0}, {0, 0, 0}},
               "unused vertices 0, 5 and 6 get (0, 0, 0)");
  Mesh empty;
  empty.positions = {{0, 0, 0}, {1, 0, 0}};
  expectSmooth(ex02, empty, {{0, 0, 0}, {0, 0, 0}}, "no triangles: every vertex unused");
  const std::vector<Vec3> none = ex02.smoothNormals(Mesh{});
  EXPECT_TRUE(none.empty()) << "smoothNormals(empty mesh) returned " << none.size() << " normals, expected 0";
}

EX02_TEST(EX2_9_smoothNormals, OctahedronVerticesPointOutward) {
  // 8 counter-clockwise (outward) faces; by symmetry each vertex normal is its position.
  Mesh mesh;
  mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  std::vector<D3> outward;
  for (const Vec3& p : mesh.positions) outward.push_back(dbl(p));
  expectSmooth(ex02, mesh, outward, "octahedron: each vertex normal is its direction from the centre");
}

EX02_TEST(EX2_9_smoothNormals, SharedVertexOfUnequalTriangles) {
  // A fan around vertex 0 of triangles of very different areas and tilts.
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {10, 0, 1}, {0, 10, 2}, {-0.1f, 0, 0.5f}, {0, -3, -1}};
  mesh.indices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1};
  expectSmooth(ex02, mesh, expectedSmooth(mesh), "fan of unequal triangles: area-weighted sum");
}

// ---- EX2.10 normalMatrix -----------------------------------------------------------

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

// ---- GL track ------------------------------------------------------------------

// EX2.11-EX2.15 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX2_GL_table, ex02, SHADELAB_EX02_FUNCTIONS)

}  // namespace
}  // namespace shadelab

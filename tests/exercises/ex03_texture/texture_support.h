// Shared by the unit tests of exercise 03's math track (EX3.1-EX3.11, EX3.16, EX3.17, EX3.19, EX3.20), one
// file per function in this folder, built into one program, ex03_unit_tests.
// They run against the module named by SHADELAB_IMPL (a path), by default
// SHADELAB_UNIT_IMPL (the solutions, or the exercises in a student kit). Every
// function is called through the module's table, exactly as the grader calls it.
//
// A stub that throws NotImplemented fails its tests with "EX3.n name is not
// implemented"; it never aborts the run. Expected values are computed here, in
// double precision, from the contracts in shadelab/api/ex03_texture.h, never
// by calling a reference. The one exception is EX3.8 scaleImage, whose contract
// is "gluScaleImage, bit for bit": there the oracle is the real GLU
// (libGLU.so.1, loaded with dlopen; the tests that need it are skipped when it
// is missing).
//
// Where GL 2.1, Mesa and the contract disagree, the test says which behaviour
// it checks: always the contract's (docs/gl-numerics.md §3 has the
// measured Mesa behaviour).
//
// Tolerances. Texel values are in [0,1]:
//  * fetching one texel (NEAREST, a bilinear sample at a texel centre of a
//    power-of-two texture, a pick of one mip level) is exact;
//  * a blend of a few texels with weights that are exact in float (halves,
//    quarters) is within kBlendTol (a couple of float roundings);
//  * a blend whose weights come from s W - 1/2 in float (NPOT sizes, random
//    coordinates of moderate size) is within kSampleTol: the float product
//    s W is off by half an ulp of |s W| <= 20, i.e. ~1e-6 in the weight;
//  * the level of detail (a float log2) is within kLodTol.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "unit_support.h"

namespace shadelab::texture_test {

using Limits = std::numeric_limits<float>;
using D4 = glm::dvec4;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kBlendTol = 1e-6;   // a blend with float-exact weights
inline constexpr double kSampleTol = 5e-6;  // a blend with weights from s W - 1/2 in float
inline constexpr double kLodTol = 1e-5;     // a float log2
inline constexpr float kNaN = Limits::quiet_NaN();
inline constexpr float kInf = Limits::infinity();

// ---- the module under test (unit_support.h) ---------------------------------

// Reseeded before every test, so a test sees the same inputs whether it runs
// alone (as under ctest) or with the others.
inline constexpr std::uint32_t kSeed = 20240603u;
inline std::mt19937& rng() {
  static std::mt19937 generator(kSeed);
  return generator;
}
inline void reseed() { rng().seed(kSeed); }

// EX03_TEST(EX3_1_wrapIndex, Name) { ... uses `ex03` (const Ex03Table&) ... }
#define EX03_TEST(suite, name) UNIT_TEST(ex03, Ex03Table, reseed(), suite, name)

// A random float in [lo, hi).
inline float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng()); }
inline int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng()); }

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
inline std::string str(int x) { return std::to_string(x); }
inline std::string str(const Vec2& v) { return "(" + str(v.x) + ", " + str(v.y) + ")"; }
inline std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
inline std::string str(const Vec4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
inline std::string str(const D4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
inline const char* str(WrapMode m) {
  switch (m) {
    case WrapMode::Repeat: return "Repeat";
    case WrapMode::ClampToEdge: return "ClampToEdge";
    case WrapMode::MirroredRepeat: return "MirroredRepeat";
    case WrapMode::ClampToBorder: return "ClampToBorder";
  }
  return "?";
}
inline const char* str(Filter f) { return f == Filter::Nearest ? "Nearest" : "Linear"; }
inline const char* str(MipFilter m) {
  return m == MipFilter::None ? "None" : m == MipFilter::Nearest ? "Nearest" : "Linear";
}
inline const char* str(EnvMode m) {
  return m == EnvMode::Modulate ? "Modulate" : m == EnvMode::Replace ? "Replace" : "Decal";
}
inline const char* str(CubeFace f) {
  switch (f) {
    case CubeFace::PositiveX: return "PositiveX";
    case CubeFace::NegativeX: return "NegativeX";
    case CubeFace::PositiveY: return "PositiveY";
    case CubeFace::NegativeY: return "NegativeY";
    case CubeFace::PositiveZ: return "PositiveZ";
    case CubeFace::NegativeZ: return "NegativeZ";
  }
  return "?";
}
inline std::string str(const SamplerState& s) {
  return std::string("sampler{mag ") + str(s.mag) + ", min " + str(s.min) + ", mip " + str(s.mip) +
         ", wrap " + str(s.wrap_s) + "/" + str(s.wrap_t) + ", border " + str(s.border) + "}";
}

inline constexpr WrapMode kAllWraps[] = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat,
                                         WrapMode::ClampToBorder};

inline D4 dbl(const Color4& c) { return D4(c.x, c.y, c.z, c.w); }

// got must lie within tol of expected per component (tol = 0: exactly); NaN never does.
inline bool colorClose(const Color4& got, const D4& expected, double tol) {
  for (int k = 0; k < 4; ++k)
    if (!(std::fabs(static_cast<double>(got[k]) - expected[k]) <= tol)) return false;
  return true;
}

inline void expectColor(const Color4& got, const D4& expected, double tol, const std::string& call,
                        const std::string& why) {
  EXPECT_TRUE(colorClose(got, expected, tol))
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + " per component)" : " exactly") << " [" << why << "]";
}

// ---- textures -------------------------------------------------------------------

// A W x H texture whose texel (i, j) is f(i, j); `name` says what it is in messages.
struct NamedTexture {
  Texture texture;
  std::string name;
};

template <typename F>
inline NamedTexture makeTexture(int w, int h, std::string name, F f) {
  NamedTexture t{{w, h, {}}, std::move(name)};
  t.texture.texels.resize(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) t.texture.texels[static_cast<std::size_t>(j) * w + i] = f(i, j);
  return t;
}

// Random texels k/255, as a decoded RGBA8 image gives them.
inline NamedTexture randomTexture(int w, int h) {
  auto byte = [] { return static_cast<float>(uniformInt(0, 255)) / 255.0f; };
  return makeTexture(w, h, std::to_string(w) + "x" + std::to_string(h) + " random texture",
                     [&](int, int) { return Color4(byte(), byte(), byte(), byte()); });
}

// The measured row of docs/gl-numerics.md §3.2: r = (0, 85, 170, 255) / 255, along s
// (4x1) or along t (1x4); g, b, a constant.
inline constexpr int kRowBytes[4] = {0, 85, 170, 255};
inline Color4 rowTexel(int k) { return Color4(static_cast<float>(kRowBytes[k]) / 255.0f, 0.5f, 0.25f, 1.0f); }
inline NamedTexture rowAlongS() {
  return makeTexture(4, 1, "the 4x1 row r = (0, 85, 170, 255)/255", [](int i, int) { return rowTexel(i); });
}
inline NamedTexture rowAlongT() {
  return makeTexture(1, 4, "the 1x4 column r = (0, 85, 170, 255)/255", [](int, int j) { return rowTexel(j); });
}
inline const Color4 kBorder(0.1f, 0.2f, 0.3f, 0.4f);

// ---- the sampling contracts, in double precision ----------------------------------

inline double coordOrZero(float v) { return std::isfinite(v) ? static_cast<double>(v) : 0.0; }

// EX3.1 on an integral double index, exactly (fmod is exact), with no 64-bit
// integer anywhere: valid for every float coordinate times every size.
inline int wrapModel(double i, int size, WrapMode mode) {
  const double n = size;
  switch (mode) {
    case WrapMode::Repeat: {
      double r = std::fmod(i, n);
      if (r < 0) r += n;
      return static_cast<int>(r);
    }
    case WrapMode::ClampToEdge: return i < 0 ? 0 : i >= n ? size - 1 : static_cast<int>(i);
    case WrapMode::MirroredRepeat: {
      double m = std::fmod(i, 2 * n);
      if (m < 0) m += 2 * n;
      return static_cast<int>(m < n ? m : 2 * n - 1 - m);
    }
    case WrapMode::ClampToBorder: return i < 0 || i >= n ? -1 : static_cast<int>(i);
  }
  return 0;
}

inline D4 fetchModel(const Texture& t, double i, double j, WrapMode ws, WrapMode wt, const Color4& border) {
  const int x = wrapModel(i, t.width, ws), y = wrapModel(j, t.height, wt);
  return x < 0 || y < 0 ? dbl(border) : dbl(t.texel(x, y));
}

inline std::string sampleCall(const char* name, const NamedTexture& t, const Vec2& st, WrapMode ws,
                              WrapMode wt, const Color4& border) {
  return std::string(name) + "(" + t.name + ", st = " + str(st) + ", wrap_s = " + str(ws) +
         ", wrap_t = " + str(wt) + ", border = " + str(border) + ")";
}

// ---- shared by EX3.7 and EX3.8 -------------------------------------------------------

// The leading 1 bit p of n; 2p when the next bit is also 1 (n >= 1.5 p).
inline int powerModel(int n) {
  int p = 1;
  while (n >> 1 >= p) p <<= 1;  // never overflows: p <= n / 2 before the shift
  return (n & (p >> 1)) != 0 ? 2 * p : p;
}

}  // namespace shadelab::texture_test

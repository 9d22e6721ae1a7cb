// Unit tests of exercise 03's math track (EX3.1-EX3.11), run against the module
// named by SHADELAB_IMPL (a path), by default SHADELAB_UNIT_IMPL (the solutions,
// or the exercises in a student kit). Every function is called through the
// module's table, exactly as the grader calls it.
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
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/gl_context.h"
#include "shadelab/meshes.h"
#include "unit_support.h"

namespace shadelab {
namespace {

using Limits = std::numeric_limits<float>;
using D4 = glm::dvec4;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBlendTol = 1e-6;   // a blend with float-exact weights
constexpr double kSampleTol = 5e-6;  // a blend with weights from s W - 1/2 in float
constexpr double kLodTol = 1e-5;     // a float log2
constexpr float kNaN = Limits::quiet_NaN();
constexpr float kInf = Limits::infinity();

// ---- the module under test (unit_support.h) ---------------------------------

std::mt19937& rng();
void reseed();

// EX03_TEST(EX3_1_wrapIndex, Name) { ... uses `ex03` (const Ex03Table&) ... }
#define EX03_TEST(suite, name)                                              \
  void suite##_##name##_Body(const Ex03Table& ex03);                        \
  TEST(suite, name) {                                                       \
    reseed();                                                               \
    unit::runGuarded(#suite, &unit::Loaded::ex03, suite##_##name##_Body); \
  }                                                                         \
  void suite##_##name##_Body(const Ex03Table& ex03)

// Reseeded before every test, so a test sees the same inputs whether it runs
// alone (as under ctest) or with the others.
constexpr std::uint32_t kSeed = 20240603u;
std::mt19937& rng() {
  static std::mt19937 generator(kSeed);
  return generator;
}
void reseed() { rng().seed(kSeed); }

// A random float in [lo, hi).
float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng()); }
int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng()); }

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
std::string str(int x) { return std::to_string(x); }
std::string str(const Vec2& v) { return "(" + str(v.x) + ", " + str(v.y) + ")"; }
std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
std::string str(const Vec4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
std::string str(const D4& v) {
  return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
const char* str(WrapMode m) {
  switch (m) {
    case WrapMode::Repeat: return "Repeat";
    case WrapMode::ClampToEdge: return "ClampToEdge";
    case WrapMode::MirroredRepeat: return "MirroredRepeat";
    case WrapMode::ClampToBorder: return "ClampToBorder";
  }
  return "?";
}
const char* str(Filter f) { return f == Filter::Nearest ? "Nearest" : "Linear"; }
const char* str(MipFilter m) {
  return m == MipFilter::None ? "None" : m == MipFilter::Nearest ? "Nearest" : "Linear";
}
const char* str(EnvMode m) {
  return m == EnvMode::Modulate ? "Modulate" : m == EnvMode::Replace ? "Replace" : "Decal";
}
const char* str(CubeFace f) {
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
std::string str(const SamplerState& s) {
  return std::string("sampler{mag ") + str(s.mag) + ", min " + str(s.min) + ", mip " + str(s.mip) +
         ", wrap " + str(s.wrap_s) + "/" + str(s.wrap_t) + ", border " + str(s.border) + "}";
}

constexpr WrapMode kAllWraps[] = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat,
                                  WrapMode::ClampToBorder};

D4 dbl(const Color4& c) { return D4(c.x, c.y, c.z, c.w); }

// got must lie within tol of expected per component (tol = 0: exactly); NaN never does.
bool colorClose(const Color4& got, const D4& expected, double tol) {
  for (int k = 0; k < 4; ++k)
    if (!(std::fabs(static_cast<double>(got[k]) - expected[k]) <= tol)) return false;
  return true;
}

void expectColor(const Color4& got, const D4& expected, double tol, const std::string& call,
                 const std::string& why) {
  EXPECT_TRUE(colorClose(got, expected, tol))
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + " per component)" : " exactly") << " [" << why << "]";
}

void expectClose(double got, double expected, double tol, const std::string& call, const std::string& why) {
  EXPECT_TRUE(std::fabs(got - expected) <= tol)
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + ")" : " exactly") << " [" << why << "]";
}

// ---- textures -------------------------------------------------------------------

// A W x H texture whose texel (i, j) is f(i, j); `name` says what it is in messages.
struct NamedTexture {
  Texture texture;
  std::string name;
};

template <typename F>
NamedTexture makeTexture(int w, int h, std::string name, F f) {
  NamedTexture t{{w, h, {}}, std::move(name)};
  t.texture.texels.resize(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) t.texture.texels[static_cast<std::size_t>(j) * w + i] = f(i, j);
  return t;
}

// Random texels k/255, as a decoded RGBA8 image gives them.
NamedTexture randomTexture(int w, int h) {
  auto byte = [] { return static_cast<float>(uniformInt(0, 255)) / 255.0f; };
  return makeTexture(w, h, std::to_string(w) + "x" + std::to_string(h) + " random texture",
                     [&](int, int) { return Color4(byte(), byte(), byte(), byte()); });
}

// The measured row of docs/gl-numerics.md §3.2: r = (0, 85, 170, 255) / 255, along s
// (4x1) or along t (1x4); g, b, a constant.
constexpr int kRowBytes[4] = {0, 85, 170, 255};
Color4 rowTexel(int k) { return Color4(static_cast<float>(kRowBytes[k]) / 255.0f, 0.5f, 0.25f, 1.0f); }
NamedTexture rowAlongS() {
  return makeTexture(4, 1, "the 4x1 row r = (0, 85, 170, 255)/255", [](int i, int) { return rowTexel(i); });
}
NamedTexture rowAlongT() {
  return makeTexture(1, 4, "the 1x4 column r = (0, 85, 170, 255)/255", [](int, int j) { return rowTexel(j); });
}
const Color4 kBorder(0.1f, 0.2f, 0.3f, 0.4f);

// ---- the sampling contracts, in double precision ----------------------------------

double coordOrZero(float v) { return std::isfinite(v) ? static_cast<double>(v) : 0.0; }

// EX3.1 on an integral double index, exactly (fmod is exact), with no 64-bit
// integer anywhere: valid for every float coordinate times every size.
int wrapModel(double i, int size, WrapMode mode) {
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

D4 fetchModel(const Texture& t, double i, double j, WrapMode ws, WrapMode wt, const Color4& border) {
  const int x = wrapModel(i, t.width, ws), y = wrapModel(j, t.height, wt);
  return x < 0 || y < 0 ? dbl(border) : dbl(t.texel(x, y));
}

// EX3.2: s W is exact in double (24-bit mantissa times a 14-bit size).
D4 nearestModel(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  return fetchModel(t, std::floor(coordOrZero(st.x) * t.width), std::floor(coordOrZero(st.y) * t.height), ws,
                    wt, border);
}

// EX3.3, exact in double for |s W| < 2^52.
D4 bilinearModel(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  const double u = coordOrZero(st.x) * t.width - 0.5, v = coordOrZero(st.y) * t.height - 0.5;
  const double i0 = std::floor(u), j0 = std::floor(v), a = u - i0, b = v - j0;
  return (1 - a) * (1 - b) * fetchModel(t, i0, j0, ws, wt, border) +
         a * (1 - b) * fetchModel(t, i0 + 1, j0, ws, wt, border) +
         (1 - a) * b * fetchModel(t, i0, j0 + 1, ws, wt, border) +
         a * b * fetchModel(t, i0 + 1, j0 + 1, ws, wt, border);
}

std::string sampleCall(const char* name, const NamedTexture& t, const Vec2& st, WrapMode ws, WrapMode wt,
                       const Color4& border) {
  return std::string(name) + "(" + t.name + ", st = " + str(st) + ", wrap_s = " + str(ws) +
         ", wrap_t = " + str(wt) + ", border = " + str(border) + ")";
}

void expectNearest(const Ex03Table& ex03, const NamedTexture& t, const Vec2& st, WrapMode ws, WrapMode wt,
                   const Color4& border, const D4& expected, const std::string& why) {
  expectColor(ex03.sampleNearest(t.texture, st, ws, wt, border), expected, 0,
              sampleCall("sampleNearest", t, st, ws, wt, border), why);
}

void expectBilinear(const Ex03Table& ex03, const NamedTexture& t, const Vec2& st, WrapMode ws, WrapMode wt,
                    const Color4& border, const D4& expected, double tol, const std::string& why) {
  expectColor(ex03.sampleBilinear(t.texture, st, ws, wt, border), expected, tol,
              sampleCall("sampleBilinear", t, st, ws, wt, border), why);
}

// ---- EX3.1 wrapIndex ---------------------------------------------------------------

// The contract's formulas in 64-bit integers (i % n never overflows for n > 0).
long long floorMod(long long i, long long n) {
  const long long r = i % n;
  return r < 0 ? r + n : r;
}
int expectedWrap(long long i, int size, WrapMode mode) {
  const long long n = size;
  switch (mode) {
    case WrapMode::Repeat: return static_cast<int>(floorMod(i, n));
    case WrapMode::ClampToEdge: return i < 0 ? 0 : i >= n ? size - 1 : static_cast<int>(i);
    case WrapMode::MirroredRepeat: {
      const long long m = floorMod(i, 2 * n);
      return static_cast<int>(m < n ? m : 2 * n - 1 - m);
    }
    case WrapMode::ClampToBorder: return i < 0 || i >= n ? -1 : static_cast<int>(i);
  }
  return 0;
}

// Returns false (after one failure) when wrapIndex(i, size, mode) != expected.
bool checkWrap(const Ex03Table& ex03, long long i, int size, WrapMode mode, int expected, const std::string& why) {
  const int got = ex03.wrapIndex(i, size, mode);
  EXPECT_EQ(got, expected) << "wrapIndex(i = " << i << ", size = " << size << ", " << str(mode) << ") returned "
                           << got << ", expected " << expected << " [" << why << "]";
  return got == expected;
}

EX03_TEST(EX3_1_wrapIndex, HandPickedSize4) {
  struct Case {
    long long i;
    int repeat, edge, mirror, border;
  };
  // Mirrored: period 8, indices 0 1 2 3 | 3 2 1 0 | 0 1 2 3 ...
  const Case cases[] = {
      {0, 0, 0, 0, 0},   {3, 3, 3, 3, 3},   {4, 0, 3, 3, -1},  {5, 1, 3, 2, -1},  {7, 3, 3, 0, -1},
      {8, 0, 3, 0, -1},  {9, 1, 3, 1, -1},  {-1, 3, 0, 0, -1}, {-2, 2, 0, 1, -1}, {-4, 0, 0, 3, -1},
      {-5, 3, 0, 3, -1}, {-8, 0, 0, 0, -1}, {-9, 3, 0, 0, -1},
  };
  for (const Case& c : cases) {
    checkWrap(ex03, c.i, 4, WrapMode::Repeat, c.repeat, "i mod 4, non-negative (-1 -> 3, not -1)");
    checkWrap(ex03, c.i, 4, WrapMode::ClampToEdge, c.edge, "clamp to [0, 3]");
    checkWrap(ex03, c.i, 4, WrapMode::MirroredRepeat, c.mirror,
              "period 8, second half mirrored: 0 1 2 3 3 2 1 0");
    checkWrap(ex03, c.i, 4, WrapMode::ClampToBorder, c.border, "-1 (the border) outside [0, 4)");
  }
}

EX03_TEST(EX3_1_wrapIndex, EveryModeOverFivePeriods) {
  for (int size : {1, 2, 3, 4, 5, 7, 8, 64, 16384}) {
    for (WrapMode mode : kAllWraps) {
      // All calls at once (unit::callMany: one round trip through the proxy).
      std::vector<std::tuple<long long, int, WrapMode>> calls;
      for (long long i = -2LL * size - 1; i <= 3LL * size; ++i) calls.emplace_back(i, size, mode);
      const std::vector<int> got = unit::callMany(ex03.wrapIndex, calls);
      int failures = 0;
      for (std::size_t k = 0; k < calls.size() && failures < 5; ++k) {
        const long long i = std::get<0>(calls[k]);
        const int expected = expectedWrap(i, size, mode);
        EXPECT_EQ(got[k], expected) << "wrapIndex(i = " << i << ", size = " << size << ", " << str(mode)
                                    << ") returned " << got[k] << ", expected " << expected
                                    << " [i from -2 size - 1 to 3 size]";
        if (got[k] != expected) ++failures;
      }
    }
  }
}

EX03_TEST(EX3_1_wrapIndex, HugeIndices) {
  const long long p40 = 1LL << 40;
  const long long values[] = {p40,       -p40,      p40 + 1,   p40 - 1, -p40 + 1, -p40 - 1, 3 * p40 + 5,
                              -3 * p40 - 5, LLONG_MAX, LLONG_MIN, LLONG_MAX - 1, LLONG_MIN + 1};
  for (int size : {1, 2, 3, 4, 5, 7, 640, 16384})
    for (WrapMode mode : kAllWraps)
      for (long long i : values)
        checkWrap(ex03, i, size, mode, expectedWrap(i, size, mode),
                  "huge |i|: wrap in 64-bit integers, no overflow (e.g. 2^40 mod 3 = 1, -2^40 mod 3 = 2)");
}

EX03_TEST(EX3_1_wrapIndex, SizeOne) {
  for (long long i : {-1000001LL, -2LL, -1LL, 0LL, 1LL, 2LL, 999999LL}) {
    checkWrap(ex03, i, 1, WrapMode::Repeat, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::ClampToEdge, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::MirroredRepeat, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::ClampToBorder, i == 0 ? 0 : -1, "a 1-texel side: texel 0 only at i = 0");
  }
}

// ---- EX3.2 sampleNearest ------------------------------------------------------------

// docs/gl-numerics.md §3.2, "NEAREST on a 4-texel row r = (0, 85, 170, 255)", row
// by row; -1 is the border color. The CLAMP column is GL's CLAMP_TO_EDGE
// (the contract's ClampToEdge). Two MIRRORED_REPEAT cells differ from the
// table, marked below: the contract mirrors the texel *index* (m = i mod 2N;
// m < N ? m : 2N - 1 - m, as GL 4.x and Vulkan define it), while llvmpipe
// mirrors the *coordinate* (1 - frac(s), GL 2.1's wording), and the two differ
// exactly where s N lands on a texel boundary inside a mirrored period. The
// test checks the contract.
struct TableRow {
  float s;
  int repeat, edge, border, mirror;  // texel index 0..3, or -1 for the border
  const char* note;
};
const TableRow kNearestTable[] = {
    {0.2499999f, 0, 0, 0, 0, "just below texel 1"},
    {0.25f, 1, 1, 1, 1, "s N = 1 exactly: texel 1"},
    {0.9999999f, 3, 3, 3, 3, "just below 1"},
    {1.0f, 0, 3, -1, 3, "s = 1: Repeat wraps to texel 0, the clamps give the last texel or the border"},
    {1.25f, 1, 3, -1, 2,
     "i = 5; Mirrored: 5 mod 8 = 5 -> 8 - 1 - 5 = texel 2 (170) by the contract; llvmpipe measured 255"},
    {-0.25f, 3, 0, -1, 0,
     "i = -1 (floor, not truncation); Mirrored: -1 mod 8 = 7 -> texel 0 (0) by the contract; llvmpipe "
     "measured 85"},
    {-1e-7f, 3, 0, -1, 0, "i = floor(-4e-7) = -1"},
    {-1.0f, 0, 0, -1, 3, "i = -4"},
    {1000000.3f, 1, 3, -1, 1, "s = 1000000.3125 in float, i = 4000001"},
};

int tableIndex(const TableRow& r, WrapMode mode) {
  switch (mode) {
    case WrapMode::Repeat: return r.repeat;
    case WrapMode::ClampToEdge: return r.edge;
    case WrapMode::MirroredRepeat: return r.mirror;
    case WrapMode::ClampToBorder: return r.border;
  }
  return 0;
}

std::string byteOrBorder(int index) { return index < 0 ? std::string("the border") : str(kRowBytes[index]); }

EX03_TEST(EX3_2_sampleNearest, MeasuredTableAlongS) {
  const NamedTexture row = rowAlongS();
  for (const TableRow& r : kNearestTable)
    for (WrapMode mode : kAllWraps) {
      const int index = tableIndex(r, mode);
      expectNearest(ex03, row, {r.s, 0.5f}, mode, mode, kBorder, index < 0 ? dbl(kBorder) : dbl(rowTexel(index)),
                    "r = " + byteOrBorder(index) + ": " + r.note);
    }
}

EX03_TEST(EX3_2_sampleNearest, MeasuredTableAlongT) {
  const NamedTexture column = rowAlongT();
  for (const TableRow& r : kNearestTable)
    for (WrapMode mode : kAllWraps) {
      const int index = tableIndex(r, mode);
      expectNearest(ex03, column, {0.5f, r.s}, mode, mode, kBorder,
                    index < 0 ? dbl(kBorder) : dbl(rowTexel(index)),
                    "the same table along t: r = " + byteOrBorder(index) + ": " + r.note);
    }
}

EX03_TEST(EX3_2_sampleNearest, StiffCoordinates) {
  const NamedTexture row = rowAlongS();
  struct Stiff {
    float s;
    const char* note;
  };
  const Stiff stiff[] = {
      {-0.0f, "-0: floor(-0) = -0, texel 0"},
      {8388608.0f, "2^23: s N = 2^25, Repeat/Mirrored texel 0"},
      {-8388608.0f, "-2^23"},
      {1e9f, "1e9: s N = 4e9 overflows int32 (llvmpipe returns texel 0 for the clamps there)"},
      {-1e9f, "-1e9"},
      {1e20f, "1e20: s N beyond int64; an integer multiple of 8, so Repeat/Mirrored give texel 0"},
      {Limits::max(), "FLT_MAX"},
      {-Limits::max(), "-FLT_MAX"},
      {Limits::denorm_min(), "the smallest positive float: texel 0"},
      {-Limits::denorm_min(), "the smallest negative float: floor gives -1"},
      {kNaN, "NaN counts as 0: texel 0 for every mode (llvmpipe gives the border for CLAMP_TO_BORDER)"},
      {kInf, "+Inf counts as 0: texel 0 (llvmpipe gives texel 0 for the clamps too)"},
      {-kInf, "-Inf counts as 0: texel 0"},
  };
  for (const Stiff& c : stiff)
    for (WrapMode mode : kAllWraps) {
      const Vec2 st(c.s, 0.5f);
      expectNearest(ex03, row, st, mode, mode, kBorder, nearestModel(row.texture, st, mode, mode, kBorder), c.note);
      const Vec2 ts(0.375f, c.s);  // the same coordinate as t (texel 1 along s)
      expectNearest(ex03, row, ts, mode, mode, kBorder, nearestModel(row.texture, ts, mode, mode, kBorder),
                    std::string("as t on a 1-texel-high row: ") + c.note);
    }
}

// floor(s W) up to 2^62 fits an int64 exactly, so the contract ("do the floor
// in double and wrap in 64-bit integers") fixes every texel. With an NPOT
// width the wrap must use the exact index: clamping the index to some bound
// first (say 1e15) moves it to another texel (1e15 mod 3 = 1, but 2^50 3 mod 3 = 0).
EX03_TEST(EX3_2_sampleNearest, HugeCoordinatesWrapExactly) {
  for (int w : {3, 5, 6, 7, 12}) {
    const NamedTexture row = makeTexture(w, 1, "the " + std::to_string(w) + "x1 row r = i / 16",
                                         [](int i, int) { return Color4(float(i) / 16.0f, 0, 0, 1); });
    std::vector<float> coords;
    for (int k = 24; k <= 61; ++k)
      for (float m : {1.0f, 1.25f, 1.75f, 1.9999999f}) {
        const float s = std::ldexp(m, k);
        if (std::fabs(double(s) * w) < 0x1p62) {
          coords.push_back(s);
          coords.push_back(-s);
        }
      }
    int failures = 0;
    for (float s : coords)
      for (WrapMode mode : {WrapMode::Repeat, WrapMode::MirroredRepeat, WrapMode::ClampToEdge}) {
        if (failures >= 8) break;
        const Vec2 st(s, 0.5f);
        const D4 expected = nearestModel(row.texture, st, mode, mode, kBorder);
        const Color4 got = ex03.sampleNearest(row.texture, st, mode, mode, kBorder);
        if (!colorClose(got, expected, 0)) ++failures;
        expectColor(got, expected, 0, sampleCall("sampleNearest", row, st, mode, mode, kBorder),
                    "texel " + str(wrapModel(std::floor(double(s) * w), w, mode)) + ": i = floor(s W) = " +
                        str(std::floor(double(s) * w)) + " fits an int64; wrap that exact index");
      }
  }
}

// Random NPOT textures and coordinates in [-3, 4), every wrap pair: exactly the texel.
EX03_TEST(EX3_2_sampleNearest, NpotMatchesContract) {
  for (const auto& [w, h] : {std::pair{3, 5}, std::pair{5, 3}, std::pair{1, 7}, std::pair{6, 1}, std::pair{1, 1}}) {
    const NamedTexture t = randomTexture(w, h);
    const Color4 border(0.9f, 0.1f, 0.5f, 0.3f);
    for (WrapMode ws : kAllWraps)
      for (WrapMode wt : kAllWraps) {
        int failures = 0;
        for (int n = 0; n < 200 && failures < 5; ++n) {
          Vec2 st(uniform(-3, 4), uniform(-3, 4));
          if (n % 10 == 0) st.x = float(uniformInt(-3 * w, 4 * w)) / float(w);  // on texel boundaries
          if (n % 10 == 1) st.y = float(uniformInt(-3 * h, 4 * h)) / float(h);
          const D4 expected = nearestModel(t.texture, st, ws, wt, border);
          const Color4 got = ex03.sampleNearest(t.texture, st, ws, wt, border);
          if (!colorClose(got, expected, 0)) ++failures;
          expectColor(got, expected, 0, sampleCall("sampleNearest", t, st, ws, wt, border),
                      "texel (" + str(wrapModel(std::floor(double(st.x) * w), w, ws)) + ", " +
                          str(wrapModel(std::floor(double(st.y) * h), h, wt)) + ") (-1: the border)");
        }
      }
  }
}

// ---- EX3.3 sampleBilinear ---------------------------------------------------------

EX03_TEST(EX3_3_sampleBilinear, TexelCentresGiveTheTexel) {
  // Power-of-two sizes: (i + 1/2) / N is exact in float, the weights are 0 and 1.
  const NamedTexture row = rowAlongS(), column = rowAlongT();
  const NamedTexture square = randomTexture(4, 8);
  for (WrapMode mode : kAllWraps) {
    for (int k = 0; k < 4; ++k) {
      const float c = (float(k) + 0.5f) / 4.0f;
      expectBilinear(ex03, row, {c, 0.5f}, mode, mode, kBorder, dbl(rowTexel(k)), 0,
                     "the centre of texel " + str(k) + ": weights 1 and 0, the texel exactly");
      expectBilinear(ex03, column, {0.5f, c}, mode, mode, kBorder, dbl(rowTexel(k)), 0,
                     "the centre of texel " + str(k) + " along t");
    }
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 4; ++i) {
        const Vec2 st((float(i) + 0.5f) / 4.0f, (float(j) + 0.5f) / 8.0f);
        expectBilinear(ex03, square, st, mode, mode, kBorder, dbl(square.texture.texel(i, j)), 0,
                       "the centre of texel (" + str(i) + ", " + str(j) + ")");
      }
  }
  // NPOT: (i + 1/2) / N is rounded, the weights are 0 and 1 up to rounding.
  const NamedTexture npot = randomTexture(3, 5);
  for (WrapMode mode : kAllWraps)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 3; ++i) {
        const Vec2 st((float(i) + 0.5f) / 3.0f, (float(j) + 0.5f) / 5.0f);
        expectBilinear(ex03, npot, st, mode, mode, kBorder, dbl(npot.texture.texel(i, j)), kSampleTol,
                       "the centre of texel (" + str(i) + ", " + str(j) + ") of an NPOT texture");
      }
}

EX03_TEST(EX3_3_sampleBilinear, MidpointsGiveTheAverage) {
  const NamedTexture row = rowAlongS(), column = rowAlongT();
  for (WrapMode mode : kAllWraps)
    for (int k = 1; k < 4; ++k) {
      const float s = float(k) / 4.0f;  // between texels k-1 and k
      const D4 average = 0.5 * (dbl(rowTexel(k - 1)) + dbl(rowTexel(k)));
      expectBilinear(ex03, row, {s, 0.5f}, mode, mode, kBorder, average, kBlendTol,
                     "s = k/N: weight exactly 1/2, the average of texels " + str(k - 1) + " and " + str(k));
      expectBilinear(ex03, column, {0.5f, s}, mode, mode, kBorder, average, kBlendTol,
                     "t = k/N: the average of texels " + str(k - 1) + " and " + str(k) + " along t");
    }
  // A 2D midpoint: the average of four texels.
  const NamedTexture square = randomTexture(4, 4);
  const auto& tx = square.texture;
  for (int j = 1; j < 4; ++j)
    for (int i = 1; i < 4; ++i) {
      const D4 average = 0.25 * (dbl(tx.texel(i - 1, j - 1)) + dbl(tx.texel(i, j - 1)) +
                                 dbl(tx.texel(i - 1, j)) + dbl(tx.texel(i, j)));
      expectBilinear(ex03, square, {float(i) / 4.0f, float(j) / 4.0f}, WrapMode::Repeat, WrapMode::Repeat,
                     kBorder, average, kBlendTol, "a texel corner: the average of the four texels around it");
    }
}

// s = (k + f) / N with f in {0, 1/4, 1/2, 3/4}: u = k + f - 1/2 and the weights
// are exact in float; every k from -N to 2N and every wrap.
EX03_TEST(EX3_3_sampleBilinear, WeightsAtQuarterTexels) {
  const NamedTexture row = rowAlongS();
  for (WrapMode mode : kAllWraps)
    for (int k = -4; k <= 8; ++k)
      for (float f : {0.0f, 0.25f, 0.5f, 0.75f}) {
        const Vec2 st((float(k) + f) / 4.0f, 0.5f);
        const double u = (k + f) - 0.5, a = u - std::floor(u);
        expectBilinear(ex03, row, st, mode, mode, kBorder, bilinearModel(row.texture, st, mode, mode, kBorder),
                       kBlendTol,
                       "u = s N - 1/2 = " + str(u) + ": texels " +
                           str(wrapModel(std::floor(u), 4, mode)) + " and " +
                           str(wrapModel(std::floor(u) + 1, 4, mode)) + " (-1: the border) with weights " +
                           str(1 - a) + " and " + str(a));
      }
}

EX03_TEST(EX3_3_sampleBilinear, RepeatAndClampAtTheEdges) {
  const NamedTexture row = rowAlongS();
  const D4 t0 = dbl(rowTexel(0)), t3 = dbl(rowTexel(3)), b = dbl(kBorder);
  expectBilinear(ex03, row, {0, 0.5f}, WrapMode::Repeat, WrapMode::Repeat, kBorder, 0.5 * (t3 + t0), kBlendTol,
                 "s = 0, Repeat: u = -1/2, half texel 3 (wrapped from -1) and half texel 0");
  expectBilinear(ex03, row, {1, 0.5f}, WrapMode::Repeat, WrapMode::Repeat, kBorder, 0.5 * (t3 + t0), kBlendTol,
                 "s = 1, Repeat: half texel 3 and half texel 0 (wrapped from 4)");
  expectBilinear(ex03, row, {0, 0.5f}, WrapMode::ClampToEdge, WrapMode::ClampToEdge, kBorder, t0, kBlendTol,
                 "s = 0, ClampToEdge: both taps on texel 0");
  expectBilinear(ex03, row, {1, 0.5f}, WrapMode::ClampToEdge, WrapMode::ClampToEdge, kBorder, t3, kBlendTol,
                 "s = 1, ClampToEdge: both taps on texel 3");
  expectBilinear(ex03, row, {0, 0.5f}, WrapMode::MirroredRepeat, WrapMode::MirroredRepeat, kBorder, t0,
                 kBlendTol, "s = 0, MirroredRepeat: index -1 mirrors to texel 0");
  expectBilinear(ex03, row, {0, 0.5f}, WrapMode::ClampToBorder, WrapMode::ClampToBorder, kBorder, 0.5 * (b + t0),
                 kBlendTol, "s = 0, ClampToBorder: half the border, half texel 0 (as GL and llvmpipe)");
  expectBilinear(ex03, row, {1, 0.5f}, WrapMode::ClampToBorder, WrapMode::ClampToBorder, kBorder, 0.5 * (t3 + b),
                 kBlendTol, "s = 1, ClampToBorder: half texel 3, half the border");
  expectBilinear(ex03, row, {-0.0f, 0.5f}, WrapMode::Repeat, WrapMode::Repeat, kBorder, 0.5 * (t3 + t0),
                 kBlendTol, "s = -0 is s = 0");
}

EX03_TEST(EX3_3_sampleBilinear, ClampToBorderBlendsTowardTheBorder) {
  const NamedTexture row = rowAlongS();
  const D4 t0 = dbl(rowTexel(0)), t3 = dbl(rowTexel(3)), b = dbl(kBorder);
  const WrapMode cb = WrapMode::ClampToBorder;
  expectBilinear(ex03, row, {-0.0625f, 0.5f}, cb, cb, kBorder, 0.75 * b + 0.25 * t0, kBlendTol,
                 "u = -0.75: 3/4 border, 1/4 texel 0");
  expectBilinear(ex03, row, {-0.125f, 0.5f}, cb, cb, kBorder, b, kBlendTol,
                 "u = -1: the border on both taps (weights 1 and 0)");
  expectBilinear(ex03, row, {-0.3f, 0.5f}, cb, cb, kBorder, b, kBlendTol, "far outside: only the border");
  expectBilinear(ex03, row, {1.0625f, 0.5f}, cb, cb, kBorder, 0.25 * t3 + 0.75 * b, kBlendTol,
                 "u = 3.75: 1/4 texel 3, 3/4 border");
  expectBilinear(ex03, row, {1.5f, 0.5f}, cb, cb, kBorder, b, kBlendTol, "far outside: only the border");
  // Along t on the 4x1 row (height 1): t = 0.75 is half a texel up, v = 0.25.
  expectBilinear(ex03, row, {0.125f, 0.75f}, cb, cb, kBorder, 0.75 * t0 + 0.25 * b, kBlendTol,
                 "t = 0.75 on a 1-texel-high row: v = 1/4, 3/4 texel 0 and 1/4 border");
  expectBilinear(ex03, row, {0.125f, 0.75f}, cb, WrapMode::ClampToEdge, kBorder, t0, kBlendTol,
                 "the same with ClampToEdge along t: texel 0 only");
  // The corner: border on three taps.
  expectBilinear(ex03, row, {-0.0625f, 0.25f}, cb, cb, kBorder, 0.75 * 0.75 * b + 0.25 * 0.25 * b +
                     0.75 * 0.25 * b + 0.25 * 0.75 * t0, kBlendTol,
                 "s, t just outside the corner: u = -0.75, v = -0.25; only tap (0, 0) is inside, weight 3/16");
}

EX03_TEST(EX3_3_sampleBilinear, OneByOneTexture) {
  const Color4 texel(0.2f, 0.4f, 0.6f, 0.8f);
  const NamedTexture one = makeTexture(1, 1, "the 1x1 texture (0.2, 0.4, 0.6, 0.8)", [&](int, int) { return texel; });
  const float coords[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, -3.3f, 7.9f, 1e9f, kNaN, kInf};
  for (WrapMode mode : {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat})
    for (float s : coords)
      for (float t : {0.5f, 0.1f, -2.7f}) {
        expectBilinear(ex03, one, {s, t}, mode, mode, kBorder, dbl(texel), kBlendTol,
                       "a 1x1 texture: every tap is its texel");
      }
  const WrapMode cb = WrapMode::ClampToBorder;
  const D4 c = dbl(texel), b = dbl(kBorder);
  expectBilinear(ex03, one, {0.5f, 0.5f}, cb, cb, kBorder, c, 0,
                 "the centre: u = v = 0, the texel exactly (gl-numerics §5.11)");
  expectBilinear(ex03, one, {0.25f, 0.5f}, cb, cb, kBorder, 0.25 * b + 0.75 * c, kBlendTol,
                 "u = -1/4: 1/4 border, 3/4 texel");
  expectBilinear(ex03, one, {0.75f, 0.5f}, cb, cb, kBorder, 0.75 * c + 0.25 * b, kBlendTol,
                 "u = 1/4: 3/4 texel, 1/4 border");
  expectBilinear(ex03, one, {0.0f, 0.5f}, cb, cb, kBorder, 0.5 * (b + c), kBlendTol, "s = 0: half and half");
  expectBilinear(ex03, one, {1.5f, 0.5f}, cb, cb, kBorder, b, kBlendTol, "u = 1: the border only");
  expectBilinear(ex03, one, {0.25f, 0.25f}, cb, cb, kBorder, 0.5625 * c + 0.4375 * b, kBlendTol,
                 "u = v = -1/4: the texel with weight 9/16, the border 7/16");
}

EX03_TEST(EX3_3_sampleBilinear, OneByNAndNByOne) {
  const NamedTexture column = makeTexture(1, 8, "the 1x8 column r = j / 8",
                                          [](int, int j) { return Color4(float(j) / 8.0f, 1, 0, 1); });
  const NamedTexture row = makeTexture(8, 1, "the 8x1 row r = i / 8",
                                       [](int i, int) { return Color4(float(i) / 8.0f, 1, 0, 1); });
  for (WrapMode mode : kAllWraps)
    for (int k = -8; k <= 16; ++k)
      for (float f : {0.0f, 0.25f, 0.5f}) {
        const float c = (float(k) + f) / 8.0f;
        // Along the 1-texel side the coordinate is 0.5 (the centre), so even
        // ClampToBorder reads no border there.
        const Vec2 st_col(0.5f, c), st_row(c, 0.5f);
        expectBilinear(ex03, column, st_col, mode, mode, kBorder,
                       bilinearModel(column.texture, st_col, mode, mode, kBorder), kBlendTol,
                       "v = t N - 1/2 = " + str(double(k) + f - 0.5) + ", u = 0");
        expectBilinear(ex03, row, st_row, mode, mode, kBorder, bilinearModel(row.texture, st_row, mode, mode, kBorder),
                       kBlendTol, "u = s N - 1/2 = " + str(double(k) + f - 0.5) + ", v = 0");
      }
  // Off the centre of the 1-texel side: Repeat/Clamp/Mirrored read the same
  // column twice; ClampToBorder blends in the border.
  const Vec2 st(0.3f, 0.5f / 8.0f);  // u = -0.2, texel row 0
  const D4 t0 = dbl(column.texture.texel(0, 0)), b = dbl(kBorder);
  for (WrapMode ws : {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat})
    expectBilinear(ex03, column, st, ws, WrapMode::Repeat, kBorder, t0, kBlendTol,
                   "s = 0.3 on a 1-texel-wide column: both taps in the one column");
  expectBilinear(ex03, column, st, WrapMode::ClampToBorder, WrapMode::Repeat, kBorder, 0.2 * b + 0.8 * t0,
                 kSampleTol, "s = 0.3, ClampToBorder along s: u = -0.2, 0.2 border and 0.8 texel");
}

EX03_TEST(EX3_3_sampleBilinear, NaNAndInfCountAsZero) {
  const NamedTexture row = rowAlongS();
  const NamedTexture square = randomTexture(3, 5);
  for (WrapMode mode : kAllWraps)
    for (float bad : {kNaN, kInf, -kInf}) {
      const std::string what = str(bad) + " counts as 0";
      expectBilinear(ex03, row, {bad, 0.5f}, mode, mode, kBorder,
                     bilinearModel(row.texture, {0.0f, 0.5f}, mode, mode, kBorder), kBlendTol,
                     what + ": the same as s = 0");
      expectBilinear(ex03, square, {0.3f, bad}, mode, mode, kBorder,
                     bilinearModel(square.texture, {0.3f, 0.0f}, mode, mode, kBorder), kSampleTol,
                     what + ": the same as t = 0");
      expectBilinear(ex03, square, {bad, bad}, mode, mode, kBorder,
                     bilinearModel(square.texture, {0.0f, 0.0f}, mode, mode, kBorder), kBlendTol,
                     what + ": the same as (0, 0)");
    }
}

EX03_TEST(EX3_3_sampleBilinear, HugeCoordinates) {
  const NamedTexture row = rowAlongS();
  const D4 t0 = dbl(rowTexel(0)), t1 = dbl(rowTexel(1)), t3 = dbl(rowTexel(3)), b = dbl(kBorder);
  // 2^20 + 1/4 is a float and u = 2^22 + 1/2 is one too: exact in float and double.
  expectBilinear(ex03, row, {1048576.25f, 0.5f}, WrapMode::Repeat, WrapMode::Repeat, kBorder, 0.5 * (t0 + t1),
                 kBlendTol, "s = 2^20 + 1/4: u = 2^22 + 1/2, texels 0 and 1 (2^22 mod 4 = 0), weights 1/2");
  expectBilinear(ex03, row, {-1048575.75f, 0.5f}, WrapMode::Repeat, WrapMode::Repeat, kBorder, 0.5 * (t0 + t1),
                 kBlendTol, "s = -2^20 + 1/4: u = -2^22 + 1/2, texels 0 and 1, weights 1/2");
  // The clamps need no weight: any huge s gives the edge texel or the border.
  // At FLT_MAX, s W overflows float to Inf (and Inf - Inf is NaN): compute u
  // in double, as EX3.2 says.
  for (float s : {1e9f, 8388608.0f, 1e20f, Limits::max()}) {
    const std::string what = s == Limits::max() ? "s = FLT_MAX (s W overflows float; use double)" : "huge s";
    expectBilinear(ex03, row, {s, 0.5f}, WrapMode::ClampToEdge, WrapMode::ClampToEdge, kBorder, t3, kBlendTol,
                   what + ", ClampToEdge: both taps clamp to texel 3 (no int overflow)");
    expectBilinear(ex03, row, {-s, 0.5f}, WrapMode::ClampToEdge, WrapMode::ClampToEdge, kBorder, t0, kBlendTol,
                   "-(" + what + "), ClampToEdge: both taps clamp to texel 0");
    expectBilinear(ex03, row, {s, 0.5f}, WrapMode::ClampToBorder, WrapMode::ClampToBorder, kBorder, b, kBlendTol,
                   what + ", ClampToBorder: the border");
    expectBilinear(ex03, row, {-s, 0.5f}, WrapMode::ClampToBorder, WrapMode::ClampToBorder, kBorder, b, kBlendTol,
                   "-(" + what + "), ClampToBorder: the border");
  }
}

// Random textures (NPOT, 1xN, Nx1) and coordinates in [-3, 4), every wrap pair.
EX03_TEST(EX3_3_sampleBilinear, NpotMatchesContract) {
  const Color4 border(0.9f, 0.1f, 0.5f, 0.3f);
  for (const auto& [w, h] : {std::pair{3, 5}, std::pair{5, 3}, std::pair{1, 5}, std::pair{5, 1}, std::pair{4, 4}}) {
    const NamedTexture t = randomTexture(w, h);
    for (WrapMode ws : kAllWraps)
      for (WrapMode wt : kAllWraps) {
        int failures = 0;
        for (int n = 0; n < 200 && failures < 5; ++n) {
          const Vec2 st(uniform(-3, 4), uniform(-3, 4));
          const D4 expected = bilinearModel(t.texture, st, ws, wt, border);
          const Color4 got = ex03.sampleBilinear(t.texture, st, ws, wt, border);
          if (!colorClose(got, expected, kSampleTol)) ++failures;
          expectColor(got, expected, kSampleTol, sampleCall("sampleBilinear", t, st, ws, wt, border),
                      "u = " + str(double(st.x) * w - 0.5) + ", v = " + str(double(st.y) * h - 0.5));
        }
      }
  }
}

// ---- EX3.4 halveTexture -------------------------------------------------------------

Texture halveModel(const Texture& in) {
  Texture out{std::max(1, in.width / 2), std::max(1, in.height / 2), {}};
  const int bx = in.width > 1 ? 2 : 1, by = in.height > 1 ? 2 : 1;
  for (int j = 0; j < out.height; ++j)
    for (int i = 0; i < out.width; ++i) {
      D4 sum(0);
      for (int y = 0; y < by; ++y)
        for (int x = 0; x < bx; ++x) sum += dbl(in.texel(bx * i + x, by * j + y));
      const D4 mean = sum / double(bx * by);
      out.texels.emplace_back(float(mean.x), float(mean.y), float(mean.z), float(mean.w));
    }
  return out;
}

// Compares a halved level with the expectation; tol 0 for dyadic texels.
void expectHalved(const Ex03Table& ex03, const Texture& in, const std::string& name, double tol,
                  const std::string& why) {
  const Texture expected = halveModel(in);
  const Texture got = ex03.halveTexture(in);
  const std::string call = "halveTexture(" + name + ")";
  ASSERT_EQ(got.width, expected.width) << call << " has width " << got.width << ", expected max(1, "
                                       << in.width << " / 2) = " << expected.width << " [" << why << "]";
  ASSERT_EQ(got.height, expected.height) << call << " has height " << got.height << ", expected max(1, "
                                         << in.height << " / 2) = " << expected.height << " [" << why << "]";
  ASSERT_EQ(got.texels.size(), expected.texels.size())
      << call << " has " << got.texels.size() << " texels for a " << got.width << "x" << got.height << " level";
  int failures = 0;
  const int bx = in.width > 1 ? 2 : 1, by = in.height > 1 ? 2 : 1;
  for (int j = 0; j < expected.height && failures < 5; ++j)
    for (int i = 0; i < expected.width && failures < 5; ++i) {
      const Color4 g = got.texel(i, j);
      const D4 e = dbl(expected.texel(i, j));
      const bool ok = colorClose(g, e, tol);
      if (!ok) ++failures;
      EXPECT_TRUE(ok) << call << ": texel (" << i << ", " << j << ") is " << str(g) << ", expected " << str(e)
                      << ", the mean of the " << bx << "x" << by << " block at (" << bx * i << ", " << by * j
                      << ")" << (tol > 0 ? " (within " + str(tol) + ")" : " exactly") << " [" << why << "]";
    }
}

// Texels that are multiples of 1/64: every mean of 2 or 4 is exact in float.
Texture dyadic(int w, int h) {
  Texture t{w, h, {}};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      auto v = [&](int salt) { return float((i * 7 + j * 13 + salt * 5) % 64) / 64.0f; };
      t.texels.emplace_back(v(0), v(1), v(2), v(3));
    }
  return t;
}

EX03_TEST(EX3_4_halveTexture, FourByFourToTwoByTwo) {
  expectHalved(ex03, dyadic(4, 4), "a 4x4 texture of multiples of 1/64", 0, "each texel the mean of a 2x2 block");
  const Texture r = randomTexture(4, 4).texture;
  expectHalved(ex03, r, "a 4x4 texture of random k/255", kBlendTol, "each texel the mean of a 2x2 block");
  // A hand-checked block: r = 0, 1/4, 1/2, 1 -> 7/16.
  Texture hand{2, 2, {Color4(0, 1, 0, 1), Color4(0.25f, 1, 0, 1), Color4(0.5f, 1, 0, 0), Color4(1, 1, 0, 0)}};
  const Texture got = ex03.halveTexture(hand);
  ASSERT_TRUE(got.width == 1 && got.height == 1 && got.texels.size() == 1)
      << "halveTexture(2x2) returned a " << got.width << "x" << got.height << " level, expected 1x1";
  expectColor(got.texels[0], {0.4375, 1, 0, 0.5}, 0, "halveTexture(2x2: r = 0, 0.25, 0.5, 1; a = 1, 1, 0, 0)",
              "the mean of the four texels");
}

EX03_TEST(EX3_4_halveTexture, OddSizesDropTheLastRowAndColumn) {
  expectHalved(ex03, dyadic(5, 3), "a 5x3 texture", 0,
               "5x3 -> 2x1: the 2x2 blocks at (0, 0) and (2, 0); column 4 and row 2 are dropped");
  expectHalved(ex03, dyadic(3, 3), "a 3x3 texture", 0, "3x3 -> 1x1: the 2x2 block at (0, 0)");
  expectHalved(ex03, dyadic(7, 5), "a 7x5 texture", 0, "7x5 -> 3x2");
  expectHalved(ex03, dyadic(3, 2), "a 3x2 texture", 0, "3x2 -> 1x1");
  expectHalved(ex03, dyadic(640, 3), "a 640x3 texture", 0, "640x3 -> 320x1");
}

EX03_TEST(EX3_4_halveTexture, OneByNAndNByOne) {
  expectHalved(ex03, dyadic(1, 6), "a 1x6 texture", 0, "1x6 -> 1x3: the mean of each pair along t");
  expectHalved(ex03, dyadic(1, 5), "a 1x5 texture", 0, "1x5 -> 1x2: pairs along t, the last texel dropped");
  expectHalved(ex03, dyadic(6, 1), "a 6x1 texture", 0, "6x1 -> 3x1: the mean of each pair along s");
  expectHalved(ex03, dyadic(7, 1), "a 7x1 texture", 0, "7x1 -> 3x1: pairs along s, the last texel dropped");
  expectHalved(ex03, dyadic(2, 1), "a 2x1 texture", 0, "2x1 -> 1x1: the mean of the two");
  expectHalved(ex03, dyadic(1, 2), "a 1x2 texture", 0, "1x2 -> 1x1: the mean of the two");
  expectHalved(ex03, dyadic(1, 3), "a 1x3 texture", 0, "1x3 -> 1x1: the mean of the first two");
}

EX03_TEST(EX3_4_halveTexture, OneByOneStaysTheSame) {
  const Texture one{1, 1, {Color4(0.1f, 0.2f, 0.3f, 0.4f)}};
  expectHalved(ex03, one, "the 1x1 texture (0.1, 0.2, 0.3, 0.4)", 0, "1x1 -> 1x1, the same texel");
}

// A whole chain, 12x5 down to 1x1 and once more: each step from the module's own previous level.
EX03_TEST(EX3_4_halveTexture, ChainDownToOneByOne) {
  Texture level = randomTexture(12, 5).texture;
  const int sizes[][2] = {{6, 2}, {3, 1}, {1, 1}, {1, 1}};
  for (const auto& size : sizes) {
    const std::string name = std::to_string(level.width) + "x" + std::to_string(level.height) + " level";
    expectHalved(ex03, level, name, kBlendTol,
                 "the chain 12x5 -> 6x2 -> 3x1 -> 1x1 -> 1x1");
    if (::testing::Test::HasFatalFailure()) return;
    level = ex03.halveTexture(level);
    ASSERT_TRUE(level.width == size[0] && level.height == size[1]);
  }
}

EX03_TEST(EX3_4_halveTexture, RandomSizes) {
  for (int n = 0; n < 40; ++n) {
    const int w = uniformInt(1, 17), h = uniformInt(1, 17);
    const NamedTexture t = randomTexture(w, h);
    expectHalved(ex03, t.texture, t.name, kBlendTol, "means of 2x2 blocks (pairs where a side is 1)");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// ---- EX3.5 levelOfDetail ------------------------------------------------------------

double lodModel(const Vec2& dx, const Vec2& dy, int w, int h) {
  const double rx = std::hypot(double(dx.x) * w, double(dx.y) * h);
  const double ry = std::hypot(double(dy.x) * w, double(dy.y) * h);
  return std::log2(std::max(rx, ry));
}

void expectLod(const Ex03Table& ex03, const Vec2& dx, const Vec2& dy, int w, int h, double expected,
               const std::string& why) {
  const float got = ex03.levelOfDetail(dx, dy, w, h);
  expectClose(got, expected, kLodTol,
              "levelOfDetail(dst_dx = " + str(dx) + ", dst_dy = " + str(dy) + ", " + str(w) + "x" + str(h) + ")",
              why);
}

EX03_TEST(EX3_5_levelOfDetail, AxisAligned) {
  const float p = 1.0f / 256.0f;
  expectLod(ex03, {p, 0}, {0, p}, 256, 256, 0, "one texel per pixel: rho = 1, lambda = 0");
  expectLod(ex03, {2 * p, 0}, {0, 2 * p}, 256, 256, 1, "2 texels per pixel: lambda = 1");
  expectLod(ex03, {4 * p, 0}, {0, 4 * p}, 256, 256, 2, "4 texels per pixel: lambda = 2");
  expectLod(ex03, {0.5f * p, 0}, {0, 0.5f * p}, 256, 256, -1, "half a texel per pixel: lambda = -1 (magnified)");
  expectLod(ex03, {-2 * p, 0}, {0, -2 * p}, 256, 256, 1, "negative derivatives: lengths, lambda = 1");
  expectLod(ex03, {0, 2 * p}, {2 * p, 0}, 256, 256, 1, "s along y, t along x (a 90 degree rotation): lambda = 1");
}

EX03_TEST(EX3_5_levelOfDetail, RotatedIsEuclidean) {
  const float w = 64;
  const float c = static_cast<float>(1.0 / std::sqrt(2.0) / w);
  expectLod(ex03, {c, c}, {-c, c}, 64, 64, lodModel({c, c}, {-c, c}, 64, 64),
            "rotated 45 degrees, 1 texel per pixel: rho = |(1/sqrt 2, 1/sqrt 2)| = 1, lambda = 0; the max-abs "
            "approximation (softpipe) would give -0.5");
  expectLod(ex03, {2 * c, 2 * c}, {-2 * c, 2 * c}, 64, 64, lodModel({2 * c, 2 * c}, {-2 * c, 2 * c}, 64, 64),
            "rotated 45 degrees, 2 texels per pixel: lambda = 1");
  const float s30 = static_cast<float>(std::sin(kPi / 6) / w), c30 = static_cast<float>(std::cos(kPi / 6) / w);
  expectLod(ex03, {4 * c30, 4 * s30}, {-4 * s30, 4 * c30}, 64, 64,
            lodModel({4 * c30, 4 * s30}, {-4 * s30, 4 * c30}, 64, 64), "rotated 30 degrees, 4 texels per pixel: 2");
}

EX03_TEST(EX3_5_levelOfDetail, AnisotropicTakesTheLonger) {
  const float p = 1.0f / 64.0f;
  expectLod(ex03, {4 * p, 0}, {0, p}, 64, 64, 2, "4 texels per pixel along x, 1 along y: rho = max = 4");
  expectLod(ex03, {p, 0}, {0, 8 * p}, 64, 64, 3, "1 along x, 8 along y: rho = 8");
  expectLod(ex03, {3 * p, 4 * p}, {p, 0}, 64, 64, std::log2(5.0), "|(3, 4)| = 5 along x, 1 along y: log2 5");
}

EX03_TEST(EX3_5_levelOfDetail, NonSquareTextureScalesEachAxis) {
  expectLod(ex03, {1.0f / 128, 0}, {0, 2.0f / 32}, 128, 32, 1,
            "128x32: ds/dx W = 1, dt/dy H = 2: lambda = 1");
  expectLod(ex03, {0, 1.0f / 32}, {1.0f / 128, 0}, 128, 32, 0,
            "128x32: dt/dx H = 1 (t scales with H, not W), ds/dy W = 1: lambda = 0");
  expectLod(ex03, {0, 1.0f / 32}, {0, 0}, 1, 32, 0, "a 1x32 texture: dt/dx H = 1");
}

EX03_TEST(EX3_5_levelOfDetail, ZeroDerivativesGiveMinusInfinity) {
  for (const auto& [dx, dy] : {std::pair{Vec2(0, 0), Vec2(0, 0)}, std::pair{Vec2(-0.0f, 0), Vec2(0, -0.0f)}}) {
    const float got = ex03.levelOfDetail(dx, dy, 64, 64);
    EXPECT_TRUE(std::isinf(got) && got < 0)
        << "levelOfDetail(dst_dx = " << str(dx) << ", dst_dy = " << str(dy) << ", 64x64) returned " << str(got)
        << ", expected -Inf [rho = 0 gives log2(0) = -infinity, not NaN]";
  }
  expectLod(ex03, {0, 0}, {1.0f / 64, 0}, 64, 64, 0, "dst_dx = 0 alone: rho = |dst_dy W| = 1");
  expectLod(ex03, {0, 2.0f / 64}, {0, 0}, 64, 64, 1, "dst_dy = 0 alone: rho = |dst_dx H| = 2");
}

EX03_TEST(EX3_5_levelOfDetail, RandomMatchesFormula) {
  for (int n = 0; n < 300; ++n) {
    const int w = 1 << uniformInt(0, 10), h = n % 3 == 0 ? uniformInt(1, 700) : 1 << uniformInt(0, 10);
    const float scale = std::ldexp(1.0f, uniformInt(-14, 2));
    const Vec2 dx(uniform(-1, 1) * scale, uniform(-1, 1) * scale), dy(uniform(-1, 1) * scale, uniform(-1, 1) * scale);
    expectLod(ex03, dx, dy, w, h, lodModel(dx, dy, w, h),
              "log2 of the longer of |(ds/dx W, dt/dx H)| and |(ds/dy W, dt/dy H)|");
  }
}

// ---- EX3.6 sampleTexture ------------------------------------------------------------

// A chain with a pattern on level 0 and a distinct solid color per level
// below, so the level (and the filter on level 0) each sample used is visible.
// Level 0 (8x8): r = 0 on even columns, 1 on odd; g = b = 0, a = 1. At
// st = (1/4, 1/16): Nearest gives texel (2, 0), r = 0; Linear the mean of
// texels 1 and 2, r = 1/2.
const Color4 kLevelColor[4] = {{}, {0.125f, 0.25f, 0.5f, 1}, {0.25f, 0.5f, 0.125f, 0.5f}, {0.5f, 0.75f, 0.25f, 0.25f}};
const Vec2 kMipSt(0.25f, 0.0625f);
const D4 kLevel0Nearest(0, 0, 0, 1), kLevel0Linear(0.5, 0, 0, 1);

std::vector<Texture> mipChain(int levels = 4) {
  std::vector<Texture> chain;
  Texture base{8, 8, {}};
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) base.texels.emplace_back(float(i % 2), 0, 0, 1);
  chain.push_back(base);
  for (int k = 1; k < levels; ++k) {
    const int size = 8 >> k;
    chain.push_back(Texture{size, size, std::vector<Color4>(std::size_t(size) * size, kLevelColor[k])});
  }
  return chain;
}

SamplerState sampler(Filter mag, Filter min, MipFilter mip) {
  SamplerState s;
  s.mag = mag;
  s.min = min;
  s.mip = mip;
  return s;
}

void expectSample(const Ex03Table& ex03, const std::vector<Texture>& levels, const SamplerState& s, const Vec2& st,
                  float lambda, const D4& expected, double tol, const std::string& why) {
  const std::string call = "sampleTexture(" + std::to_string(levels.size()) +
                           " levels (8x8 pattern r = i mod 2, then solid colors " + str(kLevelColor[1]) + ", " +
                           str(kLevelColor[2]) + ", " + str(kLevelColor[3]) + "), " + str(s) + ", st = " + str(st) +
                           ", lambda = " + str(lambda) + ")";
  expectColor(ex03.sampleTexture(levels, s, st, lambda), expected, tol, call, why);
}

EX03_TEST(EX3_6_sampleTexture, MagnificationAtLambdaZeroAndBelow) {
  const auto chain = mipChain();
  for (MipFilter mip : {MipFilter::None, MipFilter::Nearest, MipFilter::Linear}) {
    const SamplerState nl = sampler(Filter::Nearest, Filter::Linear, mip);
    const SamplerState ln = sampler(Filter::Linear, Filter::Nearest, mip);
    for (float lambda : {0.0f, -0.0f, -0.5f, -3.0f, -kInf}) {
      expectSample(ex03, chain, nl, kMipSt, lambda, kLevel0Nearest, kBlendTol,
                   "lambda <= 0 (0 exactly included) is magnification: mag = Nearest on level 0");
      expectSample(ex03, chain, ln, kMipSt, lambda, kLevel0Linear, kBlendTol,
                   "lambda <= 0 is magnification: mag = Linear on level 0");
    }
  }
}

EX03_TEST(EX3_6_sampleTexture, MinificationUsesTheMinFilter) {
  const auto chain = mipChain();
  const SamplerState nl = sampler(Filter::Nearest, Filter::Linear, MipFilter::None);
  const SamplerState ln = sampler(Filter::Linear, Filter::Nearest, MipFilter::None);
  for (float lambda : {1e-7f, 0.25f, 0.5f, 1.0f, 2.7f, 100.0f}) {
    expectSample(ex03, chain, nl, kMipSt, lambda, kLevel0Linear, kBlendTol,
                 "lambda > 0 is minification; MipFilter::None: min = Linear on level 0, the other levels ignored");
    expectSample(ex03, chain, ln, kMipSt, lambda, kLevel0Nearest, kBlendTol,
                 "lambda > 0, MipFilter::None: min = Nearest on level 0");
  }
  // GL 2.1 would magnify here (c = 0.5 for MAG = LINEAR with MIN =
  // NEAREST_MIPMAP_*); the contract, like llvmpipe, switches at c = 0.
  const SamplerState gl21 = sampler(Filter::Linear, Filter::Nearest, MipFilter::Nearest);
  expectSample(ex03, chain, gl21, kMipSt, 0.25f, kLevel0Nearest, kBlendTol,
               "lambda = 0.25 > 0 is minification by the contract (c = 0): min = Nearest on level 0");
}

EX03_TEST(EX3_6_sampleTexture, MipNearestPicksOneLevel) {
  const auto chain = mipChain();
  const SamplerState s = sampler(Filter::Linear, Filter::Nearest, MipFilter::Nearest);
  auto level = [](int d) { return d == 0 ? kLevel0Nearest : dbl(kLevelColor[d]); };
  const std::pair<float, int> cases[] = {{1e-6f, 0}, {0.5f, 0},  {0.51f, 1}, {1.0f, 1},  {1.5f, 1},
                                         {1.51f, 2}, {2.5f, 2},  {2.51f, 3}, {3.49f, 3}, {3.51f, 3},
                                         {10.0f, 3}, {1e10f, 3}, {kInf, 3}};
  for (const auto& [lambda, d] : cases)
    expectSample(ex03, chain, s, kMipSt, lambda, level(d), kBlendTol,
                 "d = lambda <= 0.5 ? 0 : ceil(lambda + 0.5) - 1 (ties round down), clamped to the last level (3): "
                 "level " + str(d));
  const auto single = mipChain(1);
  for (float lambda : {0.75f, 2.0f, 1e10f})
    expectSample(ex03, single, s, kMipSt, lambda, kLevel0Nearest, kBlendTol,
                 "only level 0: every lambda clamps to it");
}

EX03_TEST(EX3_6_sampleTexture, MipLinearBlendsTwoLevels) {
  const auto chain = mipChain();
  const SamplerState s = sampler(Filter::Linear, Filter::Nearest, MipFilter::Linear);
  const D4 c1 = dbl(kLevelColor[1]), c2 = dbl(kLevelColor[2]), c3 = dbl(kLevelColor[3]);
  expectSample(ex03, chain, s, kMipSt, 1.25f, 0.75 * c1 + 0.25 * c2, kBlendTol,
               "lambda = 1.25: levels 1 and 2, 3/4 of level 1 and 1/4 of level 2");
  expectSample(ex03, chain, s, kMipSt, 1.0f, c1, kBlendTol, "lambda = 1: level 1 only (fraction 0)");
  expectSample(ex03, chain, s, kMipSt, 0.25f, 0.75 * kLevel0Nearest + 0.25 * c1, kBlendTol,
               "lambda = 0.25: 3/4 of level 0 (min = Nearest) and 1/4 of level 1");
  expectSample(ex03, chain, s, kMipSt, 2.75f, 0.25 * c2 + 0.75 * c3, kBlendTol,
               "lambda = 2.75: 1/4 of level 2 and 3/4 of level 3");
  for (float lambda : {3.0f, 3.5f, 4.25f, 1e10f, kInf})
    expectSample(ex03, chain, s, kMipSt, lambda, c3, kBlendTol,
                 "lambda >= 3 (the last level): both levels clamp to level 3, only level 3");
  const SamplerState linear = sampler(Filter::Nearest, Filter::Linear, MipFilter::Linear);
  expectSample(ex03, chain, linear, kMipSt, 0.5f, 0.5 * kLevel0Linear + 0.5 * c1, kBlendTol,
               "lambda = 0.5 with min = Linear: half of level 0 filtered linearly, half of level 1");
  const auto single = mipChain(1);
  for (float lambda : {0.5f, 3.0f})
    expectSample(ex03, single, s, kMipSt, lambda, kLevel0Nearest, kBlendTol, "only level 0: level 0 only");
}

EX03_TEST(EX3_6_sampleTexture, UsesTheSamplersWrapAndBorder) {
  const auto chain = mipChain();
  const Color4 border(1, 0, 1, 1);
  for (MipFilter mip : {MipFilter::None, MipFilter::Nearest, MipFilter::Linear}) {
    SamplerState s = sampler(Filter::Nearest, Filter::Nearest, mip);
    s.wrap_s = WrapMode::ClampToBorder;
    s.wrap_t = WrapMode::Repeat;
    s.border = border;
    for (float lambda : {-1.0f, 0.75f, 1.5f, 5.0f})
      expectSample(ex03, chain, s, {-0.5f, 0.3f}, lambda, dbl(border), 0,
                   "s = -0.5 with wrap_s = ClampToBorder: the sampler's border color on every level");
    s.wrap_s = WrapMode::Repeat;
    expectSample(ex03, chain, s, {kMipSt.x + 3, kMipSt.y - 2}, -1.0f, kLevel0Nearest, 0,
                 "wrap Repeat: s + 3, t - 2 is the same texel");
  }
}

// ---- EX3.7 nearestPowerOfTwo ----------------------------------------------------------

// The leading 1 bit p of n; 2p when the next bit is also 1 (n >= 1.5 p).
int powerModel(int n) {
  int p = 1;
  while (n >> 1 >= p) p <<= 1;  // never overflows: p <= n / 2 before the shift
  return (n & (p >> 1)) != 0 ? 2 * p : p;
}

EX03_TEST(EX3_7_nearestPowerOfTwo, MeasuredValues) {
  const std::pair<int, int> measured[] = {{1, 1},    {2, 2},     {3, 4},      {5, 4},    {6, 8},
                                          {12, 16},  {96, 128},  {100, 128},  {640, 512}, {768, 1024},
                                          {4, 4},    {7, 8},     {47, 32},    {48, 64},  {16384, 16384}};
  for (const auto& [n, expected] : measured) {
    const int got = ex03.nearestPowerOfTwo(n);
    EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected
                             << " [the power of two below n, or the one above when n >= 1.5 times it; "
                                "gl-numerics §4]";
  }
}

EX03_TEST(EX3_7_nearestPowerOfTwo, EverySizeUpTo5000) {
  int failures = 0;
  for (int n = 1; n <= 5000 && failures < 10; ++n) {
    const int got = ex03.nearestPowerOfTwo(n), expected = powerModel(n);
    if (got != expected) ++failures;
    EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected;
  }
}

EX03_TEST(EX3_7_nearestPowerOfTwo, AroundEachPowerOfTwo) {
  for (int k = 1; k <= 29; ++k) {
    const int p = 1 << k;
    for (int n : {p - 1, p, p + 1, p + p / 2 - 1, p + p / 2, p + p / 2 + 1, 2 * p - 1}) {
      if (n < 1 || n >= (1 << 30)) continue;
      const int got = ex03.nearestPowerOfTwo(n), expected = powerModel(n);
      EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected
                               << " [around 2^" << k << ": 1.5 x 2^" << k << " = " << p + p / 2
                               << " is the first to round up]";
    }
  }
}

// Calls f(n) in a forked child, so that a call that never returns (an endless
// loop) fails the test instead of hanging the run. Returns true with `value`
// set, or false with `why`.
bool callInChild(int (*f)(int), int n, int seconds, int& value, std::string& why) {
  int fds[2];
  if (pipe(fds) != 0) {
    why = "pipe() failed";
    return false;
  }
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    why = "fork() failed";
    return false;
  }
  if (child == 0) {
    close(fds[0]);
    alarm(static_cast<unsigned>(seconds) + 5);  // in case the parent is gone
    char message[1 + sizeof(int)] = {0};
    try {
      const int result = f(n);
      message[0] = 1;
      std::memcpy(message + 1, &result, sizeof result);
    } catch (...) {
      message[0] = 2;
    }
    const ssize_t written = write(fds[1], message, sizeof message);
    _exit(written == static_cast<ssize_t>(sizeof message) ? 0 : 1);
  }
  close(fds[1]);
  pollfd p{fds[0], POLLIN, 0};
  int ready = 0;
  do {
    ready = poll(&p, 1, seconds * 1000);
  } while (ready < 0 && errno == EINTR);
  char message[1 + sizeof(int)] = {0};
  const ssize_t got = ready > 0 ? read(fds[0], message, sizeof message) : 0;
  close(fds[0]);
  if (ready <= 0) kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  if (ready <= 0) {
    why = "did not return within " + std::to_string(seconds) + " s (an endless loop?)";
    return false;
  }
  if (got != static_cast<ssize_t>(sizeof message) || message[0] != 1) {
    why = message[0] == 2 ? std::string("threw an exception")
          : WIFSIGNALED(status) ? "crashed with signal " + std::to_string(WTERMSIG(status))
                                : std::string("exited without a result");
    return false;
  }
  std::memcpy(&value, message + 1, sizeof value);
  return true;
}

// 2^30 is the largest power of two an int holds; the sizes that round to it
// must not overflow on the way (a loop on power * 2 <= n never ends at n >= 2^30:
// 2^31 overflows). Sizes >= 1.5 x 2^30 would need 2^31 and are outside the contract.
EX03_TEST(EX3_7_nearestPowerOfTwo, LargestSizesDoNotOverflow) {
  (void)ex03.nearestPowerOfTwo(1);  // a stub throws here, in this process
  for (int n : {(1 << 30) - 1, 1 << 30, (1 << 30) + 1, (1 << 30) + (1 << 29) - 1}) {
    int got = 0;
    std::string why;
    if (!callInChild(ex03.nearestPowerOfTwo, n, 3, got, why)) {
      ADD_FAILURE() << "nearestPowerOfTwo(" << n << ") " << why << ", expected " << (1 << 30)
                    << " [2^30 is an int; 2 x 2^30 is not]";
      continue;
    }
    EXPECT_EQ(got, 1 << 30) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected 2^30 = "
                            << (1 << 30);
  }
}

// ---- EX3.8 scaleImage ---------------------------------------------------------------

// A w x h image whose four channels all hold values[k] at texel k.
Texture8 grayImage(int w, int h, const std::vector<int>& values) {
  Texture8 t{w, h, {}};
  for (int v : values)
    for (int c = 0; c < 4; ++c) t.rgba.push_back(static_cast<std::uint8_t>(v));
  return t;
}

Texture8 randomImage(int w, int h) {
  Texture8 t{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (auto& b : t.rgba) b = static_cast<std::uint8_t>(uniformInt(0, 255));
  return t;
}

std::string sizeStr(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The module's scaleImage must equal `expected` byte for byte; reports the
// first differing byte and how many differ.
void expectImage(const Texture8& got, const Texture8& expected, const std::string& call, const std::string& why) {
  ASSERT_TRUE(got.width == expected.width && got.height == expected.height &&
              got.rgba.size() == std::size_t(expected.width) * expected.height * 4)
      << call << " returned a " << sizeStr(got.width, got.height) << " image of " << got.rgba.size()
      << " bytes, expected " << sizeStr(expected.width, expected.height) << " and "
      << std::size_t(expected.width) * expected.height * 4 << " bytes [" << why << "]";
  std::size_t first = got.rgba.size(), count = 0;
  for (std::size_t k = 0; k < got.rgba.size(); ++k)
    if (got.rgba[k] != expected.rgba[k]) {
      if (count++ == 0) first = k;
    }
  if (count == 0) return;
  const std::size_t texel = first / 4;
  ADD_FAILURE() << call << ": " << count << " of " << got.rgba.size() << " bytes differ; the first at x = "
                << texel % std::size_t(expected.width) << ", y = " << texel / std::size_t(expected.width)
                << ", channel " << first % 4 << ": expected " << int(expected.rgba[first]) << ", got "
                << int(got.rgba[first]) << " [" << why << "]";
}

EX03_TEST(EX3_8_scaleImage, MeasuredExamples) {
  struct Case {
    Texture8 in;
    int w, h;
    std::vector<int> out;
    const char* why;
  };
  const Case cases[] = {
      {grayImage(2, 1, {0, 255}), 4, 1, {64, 64, 191, 191},
       "row [0, 255] 2 -> 4: a one-pixel box between texel centres, wrapping around (clamping would give 0, 64, "
       "191, 255)"},
      {grayImage(1, 2, {0, 255}), 1, 4, {64, 64, 191, 191}, "the same along t"},
      {grayImage(2, 2, {1, 2, 2, 2}), 1, 1, {1},
       "2x2 [1, 2, 2, 2] -> 1x1: the exact halving, (4 x 16-bit + 2) / 4 = 450, >> 8 = 1 (average 1.75)"},
      {grayImage(2, 1, {200, 201}), 1, 1, {201},
       "[200, 201] 2x1 -> 1x1: the box filter, (103057 + 0.5) / 2 = 51528, >> 8 = 201 (not 200)"},
      {grayImage(1, 2, {200, 201}), 1, 1, {201}, "[200, 201] 1x2 -> 1x1: 201"},
      {grayImage(3, 1, {100, 101, 101}), 1, 1, {101}, "[100, 101, 101] 3x1 -> 1x1: 101"},
  };
  for (const Case& c : cases) {
    const std::string call = "scaleImage(" + sizeStr(c.in.width, c.in.height) + " image, " + sizeStr(c.w, c.h) + ")";
    expectImage(ex03.scaleImage(c.in, c.w, c.h), grayImage(c.w, c.h, c.out), call, c.why);
  }
}

EX03_TEST(EX3_8_scaleImage, SameSizeIsTheIdentity) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{5, 3}, std::pair{16, 16}, std::pair{1, 9}}) {
    const Texture8 in = randomImage(w, h);
    expectImage(ex03.scaleImage(in, w, h), in, "scaleImage(" + sizeStr(w, h) + " random image, " + sizeStr(w, h) + ")",
                "the same size: each box is one whole input pixel, v 257 >> 8 = v");
  }
}

// Real GLU, through a GL context of the process's backend (GLU reads the pixel
// store modes with glGetIntegerv; its gl* bind to the library the backend
// loaded RTLD_GLOBAL, docs/architecture.md §2).
using GluScaleImage = GLint (*)(GLenum format, GLsizei w_in, GLsizei h_in, GLenum type_in, const void* data_in,
                                GLsizei w_out, GLsizei h_out, GLenum type_out, void* data_out);
struct Glu {
  std::unique_ptr<GlContext> context;
  GluScaleImage scaleImage = nullptr;
  std::string context_error;  // a GL context cannot be created: the test fails
  std::string missing;        // libGLU.so.1 cannot be loaded: the test is skipped
};

const Glu& glu() {
  static const Glu result = [] {
    Glu g;
    try {
      g.context = createHeadlessContext(requestedGlBackend());
    } catch (const std::exception& e) {
      g.context_error = e.what();
      return g;
    }
    g.context->gl().glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    g.context->gl().glPixelStorei(GL_PACK_ALIGNMENT, 1);
    void* library = dlopen("libGLU.so.1", RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* error = dlerror();
      g.missing = std::string("libGLU.so.1 cannot be loaded (") + (error ? error : "?") +
                  "); install it with: sudo apt-get install libglu1-mesa";
      return g;
    }
    g.scaleImage = reinterpret_cast<GluScaleImage>(dlsym(library, "gluScaleImage"));
    if (g.scaleImage == nullptr) g.missing = "libGLU.so.1 has no gluScaleImage";
    return g;
  }();
  return result;
}

Texture8 gluScale(const Texture8& in, int w, int h) {
  Texture8 out{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  const GLint error = glu().scaleImage(GL_RGBA, in.width, in.height, GL_UNSIGNED_BYTE, in.rgba.data(), w, h,
                                       GL_UNSIGNED_BYTE, out.rgba.data());
  EXPECT_EQ(error, 0) << "gluScaleImage(" << sizeStr(in.width, in.height) << " -> " << sizeStr(w, h)
                      << ") itself failed with GLU error " << error;
  return out;
}

// Compares the module with GLU on a random image for each size pair.
void expectLikeGlu(const Ex03Table& ex03, const std::vector<std::array<int, 4>>& pairs) {
  const Glu& g = glu();
  ASSERT_TRUE(g.context_error.empty()) << "no GL context for GLU: " << g.context_error;
  if (!g.missing.empty()) GTEST_SKIP() << g.missing;
  for (const auto& [w_in, h_in, w_out, h_out] : pairs) {
    const Texture8 in = randomImage(w_in, h_in);
    const Texture8 expected = gluScale(in, w_out, h_out);
    const std::string call = "scaleImage(" + sizeStr(w_in, h_in) + " random image, " + sizeStr(w_out, h_out) + ")";
    const char* why = w_in == 2 * w_out && h_in == 2 * h_out ? "gluScaleImage's exact 2x halving"
                      : w_in >= w_out && h_in >= h_out     ? "gluScaleImage's box filter (minifying)"
                      : w_in <= w_out && h_in <= h_out     ? "gluScaleImage's one-pixel box (magnifying, wrapping)"
                                                           : "gluScaleImage, minifying one side and magnifying the other";
    expectImage(ex03.scaleImage(in, w_out, h_out), expected, call, std::string(why) + ", bit for bit");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

EX03_TEST(EX3_8_scaleImage, MatchesGluOnListedSizes) {
  expectLikeGlu(ex03, {{1, 1, 4, 4},      {3, 5, 4, 4},     {5, 3, 4, 4},     {100, 60, 128, 64}, {64, 64, 32, 32},
                       {7, 7, 8, 8},      {640, 480, 512, 512}, {2, 2, 4, 4}, {255, 1, 256, 1},   {64, 32, 32, 16},
                       {64, 30, 32, 30},  {8, 8, 8, 8},     {4, 4, 1, 1},     {9, 9, 2, 2},       {1, 7, 3, 2},
                       {33, 17, 16, 64},  {1, 1, 1, 1},     {300, 1, 1, 300}, {256, 256, 3, 3},   {1, 1, 64, 64},
                       {2, 1, 1, 1},      {3, 1, 1, 1},     {2, 2, 1, 1},     {96, 12, 128, 16},  {768, 6, 1024, 8}});
}

EX03_TEST(EX3_8_scaleImage, MatchesGluOnRandomSizes) {
  std::vector<std::array<int, 4>> pairs;
  for (int n = 0; n < 60; ++n)
    pairs.push_back({uniformInt(1, 70), uniformInt(1, 70), uniformInt(1, 70), uniformInt(1, 70)});
  for (int n = 0; n < 10; ++n) {  // to the power of two gluBuild2DMipmaps would pick
    const int w = uniformInt(1, 300), h = uniformInt(1, 300);
    pairs.push_back({w, h, powerModel(w), powerModel(h)});
  }
  expectLikeGlu(ex03, pairs);
}

// ---- EX3.9 sphereMapping ------------------------------------------------------------

// The distance of s to e on the circle [0, 1).
double circular(double s, double e) {
  const double d = std::fabs(s - e);
  return std::min(d, 1 - d);
}

void expectSphere(const Ex03Table& ex03, const Vec3& p, double s, double t, double tol, const std::string& why) {
  const Vec2 got = ex03.sphereMapping(p);
  const bool in_range = got.x >= 0.0f && got.x < 1.0f;
  const bool ok = in_range && circular(got.x, s) <= tol && std::fabs(got.y - t) <= tol;
  // s within 1e-6 of 1 would print as 1: print it as 1 - d (and 0 is as right, on the circle).
  const std::string s_text = s > 1 - 1e-6 ? "1 - " + str(1 - s) + " (or 0)" : str(s);
  EXPECT_TRUE(ok) << "sphereMapping(" << str(p) << ") returned " << str(got) << ", expected (" << s_text << ", "
                  << str(t) << ") within " << str(tol) << (in_range ? "" : "; s must lie in [0, 1)") << " [" << why
                  << "]";
}

EX03_TEST(EX3_9_sphereMapping, PolesAndEquator) {
  expectSphere(ex03, {1, 0, 0}, 0, 0.5, 1e-6, "+x: longitude 0, the equator");
  expectSphere(ex03, {0, 1, 0}, 0.25, 0.5, 1e-6, "+y: a quarter turn");
  expectSphere(ex03, {-1, 0, 0}, 0.5, 0.5, 1e-6, "-x: half a turn (atan2(0, -1) = pi)");
  expectSphere(ex03, {-1, -0.0f, 0}, 0.5, 0.5, 1e-6, "-x with y = -0: atan2(-0, -1) = -pi, moved to 0.5");
  expectSphere(ex03, {0, -1, 0}, 0.75, 0.5, 1e-6, "-y: atan2 = -pi/2, moved into [0, 1): 0.75");
  expectSphere(ex03, {0, 0, 1}, 0, 1, 1e-6, "the north pole: t = 1 (s = atan2(0, 0) / 2 pi = 0)");
  expectSphere(ex03, {0, 0, -1}, 0, 0, 1e-6, "the south pole: t = 0");
  const float h = static_cast<float>(std::sqrt(0.5));
  expectSphere(ex03, {h, h, 0}, 0.125, 0.5, 1e-6, "45 degrees: s = 1/8");
  expectSphere(ex03, {h, -h, 0}, 0.875, 0.5, 1e-6, "-45 degrees: s = 7/8");
  expectSphere(ex03, {h, 0, h}, 0, 0.75, 1e-6, "latitude 45 degrees north: t = 3/4");
  expectSphere(ex03, {0, -h, -h}, 0.75, 0.25, 1e-6, "latitude 45 degrees south on -y: (3/4, 1/4)");
}

// A tiny negative y: s = 1 - tiny, which in float is 1.0 unless the result is
// moved into [0, 1) after the rounding (0 and 0.99999994 are both right).
EX03_TEST(EX3_9_sphereMapping, SIsAlwaysBelowOne) {
  for (float y : {-1e-30f, -1e-10f, -1e-8f, -1e-7f, -2e-7f, -1e-6f, -Limits::denorm_min(), -0.0f}) {
    const Vec3 p(1, y, 0);
    const double s = std::atan2(double(y), 1.0) / (2 * kPi);
    expectSphere(ex03, p, s < 0 ? s + 1 : s, 0.5, 1e-6, "just below the +x axis: s just below 1, but in [0, 1)");
    const Vec3 q(-1, y, 0);
    expectSphere(ex03, q, 0.5 + std::fabs(double(y)) / (2 * kPi), 0.5, 1e-6, "just below the -x axis");
  }
  for (int n = 0; n < 2000; ++n) {
    const double a = (n % 2 == 0 ? uniform(-1, 1) : uniform(-1e-6f, 1e-6f)) * kPi;
    const float c = float(std::cos(a)), si = float(std::sin(a));
    const double s = std::atan2(double(si), double(c)) / (2 * kPi);
    expectSphere(ex03, {c, si, 0}, s < 0 ? s + 1 : s, 0.5, 1e-6, "around the equator");
  }
}

EX03_TEST(EX3_9_sphereMapping, MatchesTheUvSphere) {
  for (const auto& [stacks, slices] : {std::pair{16, 24}, std::pair{7, 5}, std::pair{64, 128}}) {
    const Mesh sphere = meshes::uvSphere(stacks, slices);
    int failures = 0;
    for (std::size_t k = 0; k < sphere.positions.size() && failures < 5; ++k) {
      const Vec2 uv = sphere.texcoords[k];
      if (uv.x == 1.0f || uv.y == 0.0f || uv.y == 1.0f) continue;  // the seam column and the poles
      const Vec2 got = ex03.sphereMapping(sphere.positions[k]);
      const bool ok = got.x >= 0.0f && got.x < 1.0f && std::fabs(got.x - uv.x) <= 1e-5 &&
                      std::fabs(got.y - uv.y) <= 1e-5;
      if (!ok) ++failures;
      EXPECT_TRUE(ok) << "sphereMapping(" << str(sphere.positions[k]) << ") returned " << str(got)
                      << ", expected the texcoord " << str(uv) << " of meshes::uvSphere(" << stacks << ", " << slices
                      << ") vertex " << k << " within 1e-5";
    }
  }
}

EX03_TEST(EX3_9_sphereMapping, RandomPointsMatchFormula) {
  for (int n = 0; n < 1000; ++n) {
    glm::dvec3 d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const double length = glm::length(d);
    if (length < 0.1 || length > 1) continue;
    const Vec3 p(d / length);
    double s = std::atan2(double(p.y), double(p.x)) / (2 * kPi);
    if (s < 0) s += 1;
    const double t = 0.5 + std::asin(std::clamp(double(p.z), -1.0, 1.0)) / kPi;
    expectSphere(ex03, p, s, t, 2e-6, "s = atan2(y, x) / 2 pi in [0, 1), t = 1/2 + asin(z) / pi");
  }
}

// ---- EX3.10 textureEnvironment ------------------------------------------------------------

void expectEnv(const Ex03Table& ex03, EnvMode mode, const Color4& f, const Color4& c, const D4& expected,
               const std::string& why) {
  expectColor(ex03.textureEnvironment(mode, f, c), expected, kBlendTol,
              std::string("textureEnvironment(") + str(mode) + ", fragment = " + str(f) + ", texel = " + str(c) + ")",
              why);
}

EX03_TEST(EX3_10_textureEnvironment, Modulate) {
  expectEnv(ex03, EnvMode::Modulate, {0.5f, 1, 0.25f, 0.5f}, {0.5f, 0.5f, 1, 0.5f}, {0.25, 0.5, 0.25, 0.25},
            "f c per component, alpha too: 0.5 x 0.5 = 0.25");
  expectEnv(ex03, EnvMode::Modulate, {1, 1, 1, 1}, {0.2f, 0.4f, 0.6f, 0}, dbl(Color4(0.2f, 0.4f, 0.6f, 0)),
            "white fragment: the texel; a transparent texel makes alpha 0");
  expectEnv(ex03, EnvMode::Modulate, {0.3f, 0.6f, 0.9f, 0.7f}, {1, 1, 1, 1}, dbl(Color4(0.3f, 0.6f, 0.9f, 0.7f)),
            "white texel: the fragment");
}

EX03_TEST(EX3_10_textureEnvironment, Replace) {
  expectEnv(ex03, EnvMode::Replace, {0.5f, 1, 0.25f, 0.5f}, {0.2f, 0.4f, 0.6f, 0.8f},
            dbl(Color4(0.2f, 0.4f, 0.6f, 0.8f)), "the texel, alpha included");
  expectEnv(ex03, EnvMode::Replace, {0.5f, 1, 0.25f, 1}, {0.2f, 0.4f, 0.6f, 0}, dbl(Color4(0.2f, 0.4f, 0.6f, 0)),
            "the texel's alpha 0, not the fragment's 1");
}

EX03_TEST(EX3_10_textureEnvironment, Decal) {
  const Color4 f(0.1f, 0.5f, 0.9f, 0.6f);
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0, 0}, dbl(f), "texel alpha 0: the fragment, unchanged");
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0.5f, 1}, {1, 0, 0.5, f.a},
            "texel alpha 1: the texel's color, the fragment's alpha");
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0.5f, 0.25f},
            {0.75 * f.r + 0.25, 0.75 * f.g, 0.75 * f.b + 0.125, f.a},
            "texel alpha 1/4: f (1 - 1/4) + c 1/4, the fragment's alpha");
}

EX03_TEST(EX3_10_textureEnvironment, RandomMatchesFormulas) {
  auto color = [] { return Color4(uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)); };
  for (int n = 0; n < 300; ++n) {
    const Color4 f = color(), c = color();
    const D4 fd = dbl(f), cd = dbl(c);
    expectEnv(ex03, EnvMode::Modulate, f, c, fd * cd, "(f.rgb c.rgb, f.a c.a)");
    expectEnv(ex03, EnvMode::Replace, f, c, cd, "c");
    const glm::dvec3 rgb = glm::dvec3(fd) * (1 - cd.w) + glm::dvec3(cd) * cd.w;
    expectEnv(ex03, EnvMode::Decal, f, c, D4(rgb, fd.w), "(f.rgb (1 - c.a) + c.rgb c.a, f.a)");
  }
}

// ---- EX3.11 cubeMapFace -------------------------------------------------------------

// GL's table in double: the face and st of a direction.
std::pair<CubeFace, glm::dvec2> cubeModel(const Vec3& d) {
  const double x = d.x, y = d.y, z = d.z, ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  CubeFace face;
  double sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = x >= 0 ? CubeFace::PositiveX : CubeFace::NegativeX;
    sc = x >= 0 ? -z : z, tc = -y, ma = ax;
  } else if (ay >= az) {
    face = y >= 0 ? CubeFace::PositiveY : CubeFace::NegativeY;
    sc = x, tc = y >= 0 ? z : -z, ma = ay;
  } else {
    face = z >= 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ;
    sc = z >= 0 ? x : -x, tc = -y, ma = az;
  }
  return {face, {(sc / ma + 1) / 2, (tc / ma + 1) / 2}};
}

void expectCube(const Ex03Table& ex03, const Vec3& d, CubeFace face, const glm::dvec2& st, const std::string& why) {
  Vec2 got_st(-7, -7);
  const CubeFace got = ex03.cubeMapFace(d, got_st);
  const bool ok = got == face && std::fabs(got_st.x - st.x) <= kBlendTol && std::fabs(got_st.y - st.y) <= kBlendTol;
  EXPECT_TRUE(ok) << "cubeMapFace(" << str(d) << ") returned " << str(got) << " with st = " << str(got_st)
                  << ", expected " << str(face) << " with st = (" << str(st.x) << ", " << str(st.y) << ") within "
                  << str(kBlendTol) << " [" << why << "]";
}

EX03_TEST(EX3_11_cubeMapFace, TheSixAxes) {
  const std::pair<Vec3, CubeFace> axes[] = {{{1, 0, 0}, CubeFace::PositiveX},  {{-1, 0, 0}, CubeFace::NegativeX},
                                            {{0, 1, 0}, CubeFace::PositiveY},  {{0, -1, 0}, CubeFace::NegativeY},
                                            {{0, 0, 1}, CubeFace::PositiveZ},  {{0, 0, -1}, CubeFace::NegativeZ}};
  for (const auto& [d, face] : axes) expectCube(ex03, d, face, {0.5, 0.5}, "an axis: the centre of its face");
}

EX03_TEST(EX3_11_cubeMapFace, TheTablesSigns) {
  // Off-axis directions, each component distinct, so a swapped or sign-flipped
  // sc or tc shows.
  expectCube(ex03, {1, 0.5f, -0.25f}, CubeFace::PositiveX, {(0.25 + 1) / 2, (-0.5 + 1) / 2},
             "+X: sc = -z = 0.25, tc = -y = -0.5, ma = 1");
  expectCube(ex03, {-1, 0.5f, -0.25f}, CubeFace::NegativeX, {(-0.25 + 1) / 2, (-0.5 + 1) / 2},
             "-X: sc = z = -0.25, tc = -y = -0.5, |ma| = 1");
  expectCube(ex03, {0.5f, 1, -0.25f}, CubeFace::PositiveY, {(0.5 + 1) / 2, (-0.25 + 1) / 2},
             "+Y: sc = x = 0.5, tc = z = -0.25");
  expectCube(ex03, {0.5f, -1, -0.25f}, CubeFace::NegativeY, {(0.5 + 1) / 2, (0.25 + 1) / 2},
             "-Y: sc = x = 0.5, tc = -z = 0.25");
  expectCube(ex03, {0.5f, -0.25f, 1}, CubeFace::PositiveZ, {(0.5 + 1) / 2, (0.25 + 1) / 2},
             "+Z: sc = x = 0.5, tc = -y = 0.25");
  expectCube(ex03, {0.5f, -0.25f, -1}, CubeFace::NegativeZ, {(-0.5 + 1) / 2, (0.25 + 1) / 2},
             "-Z: sc = -x = -0.5, tc = -y = 0.25");
  expectCube(ex03, {2, -1.5f, 0.5f}, CubeFace::PositiveX, {(-0.25 + 1) / 2, (0.75 + 1) / 2},
             "+X with ma = 2: sc / |ma| = -0.25, tc / |ma| = 0.75");
  expectCube(ex03, {0.3f, 0.2f, -4}, CubeFace::NegativeZ, {(-0.3 / 4 + 1) / 2, (-0.2 / 4 + 1) / 2},
             "-Z with |ma| = 4");
}

EX03_TEST(EX3_11_cubeMapFace, TiesPreferXThenY) {
  expectCube(ex03, {1, 1, 0.5f}, CubeFace::PositiveX, {(-0.5 + 1) / 2, 0}, "|x| = |y|: the x face");
  expectCube(ex03, {-1, 1, 0.5f}, CubeFace::NegativeX, {(0.5 + 1) / 2, 0}, "|x| = |y|, x < 0: -X");
  expectCube(ex03, {0.5f, 1, -1}, CubeFace::PositiveY, {(0.5 + 1) / 2, 0}, "|y| = |z|: the y face");
  expectCube(ex03, {0.2f, -1, 1}, CubeFace::NegativeY, {(0.2 + 1) / 2, 0}, "|y| = |z|, y < 0: -Y, tc = -z = -1");
  expectCube(ex03, {1, 0.5f, -1}, CubeFace::PositiveX, {1, (-0.5 + 1) / 2}, "|x| = |z|: the x face");
  expectCube(ex03, {-1, 1, 1}, CubeFace::NegativeX, {1, 0}, "|x| = |y| = |z|: the x face, -X");
  expectCube(ex03, {1, -1, -1}, CubeFace::PositiveX, {1, 1}, "|x| = |y| = |z|: the x face, +X");
}

EX03_TEST(EX3_11_cubeMapFace, NonUnitDirectionGivesTheSame) {
  const Vec3 directions[] = {{1, 0.5f, -0.25f}, {-0.3f, 0.9f, 0.1f}, {0.2f, -0.1f, -0.7f}, {0.6f, -0.6f, 0.1f}};
  for (const Vec3& d : directions)
    for (float scale : {1.0f / glm::length(d), 0.001f, 3.7f, 1000.0f, 1e-20f, 1e20f}) {
      const auto [face, st] = cubeModel(d);
      expectCube(ex03, d * scale, face, st, "the direction " + str(d) + " scaled by " + str(scale) +
                                                ": st = (sc / |ma| + 1) / 2 does not depend on the length");
    }
}

EX03_TEST(EX3_11_cubeMapFace, RandomMatchesTable) {
  for (int n = 0; n < 2000; ++n) {
    const Vec3 d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    const float big = std::max({ax, ay, az});
    if (big < 1e-3f) continue;
    const auto [face, st] = cubeModel(d);
    expectCube(ex03, d, face, st, "GL's table: the major axis, then sc, tc, ma");
  }
}

// ---- GL track -------------------------------------------------------------------------

// EX3.12-EX3.15 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX3_GL_table, ex03, SHADELAB_EX03_FUNCTIONS)

}  // namespace
}  // namespace shadelab

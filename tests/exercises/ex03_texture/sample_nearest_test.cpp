// EX3.2 sampleNearest: one texel, the measured table of docs/gl-numerics.md §3.2, huge and odd coordinates.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// EX3.2: s W is exact in double (24-bit mantissa times a 14-bit size).
D4 nearestModel(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  return fetchModel(t, std::floor(coordOrZero(st.x) * t.width), std::floor(coordOrZero(st.y) * t.height), ws,
                    wt, border);
}

void expectNearest(const Ex03Table& ex03, const NamedTexture& t, const Vec2& st, WrapMode ws, WrapMode wt,
                   const Color4& border, const D4& expected, const std::string& why) {
  expectColor(ex03.sampleNearest(t.texture, st, ws, wt, border), expected, 0,
              sampleCall("sampleNearest", t, st, ws, wt, border), why);
}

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

}  // namespace
}  // namespace shadelab::texture_test

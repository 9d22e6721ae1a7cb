// EX3.3 sampleBilinear: the four-tap blend, its weights and the wrap modes at the edges.
#include <cmath>
#include <string>
#include <utility>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// EX3.3, exact in double for |s W| < 2^52.
D4 bilinearModel(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  const double u = coordOrZero(st.x) * t.width - 0.5, v = coordOrZero(st.y) * t.height - 0.5;
  const double i0 = std::floor(u), j0 = std::floor(v), a = u - i0, b = v - j0;
  return (1 - a) * (1 - b) * fetchModel(t, i0, j0, ws, wt, border) +
         a * (1 - b) * fetchModel(t, i0 + 1, j0, ws, wt, border) +
         (1 - a) * b * fetchModel(t, i0, j0 + 1, ws, wt, border) +
         a * b * fetchModel(t, i0 + 1, j0 + 1, ws, wt, border);
}

void expectBilinear(const Ex03Table& ex03, const NamedTexture& t, const Vec2& st, WrapMode ws, WrapMode wt,
                    const Color4& border, const D4& expected, double tol, const std::string& why) {
  expectColor(ex03.sampleBilinear(t.texture, st, ws, wt, border), expected, tol,
              sampleCall("sampleBilinear", t, st, ws, wt, border), why);
}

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

}  // namespace
}  // namespace shadelab::texture_test

// EX3.4 halveTexture: one mip level from the previous, means of 2x2 blocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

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

}  // namespace
}  // namespace shadelab::texture_test

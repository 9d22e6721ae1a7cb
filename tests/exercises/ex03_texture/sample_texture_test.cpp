// EX3.6 sampleTexture: magnification or minification, and the mip level(s) chosen.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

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

}  // namespace
}  // namespace shadelab::texture_test

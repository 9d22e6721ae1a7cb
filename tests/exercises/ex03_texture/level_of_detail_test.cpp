// EX3.5 levelOfDetail: lambda = log2 of the longer scaled derivative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

void expectClose(double got, double expected, double tol, const std::string& call, const std::string& why) {
  EXPECT_TRUE(std::fabs(got - expected) <= tol)
      << call << " returned " << str(got) << ", expected " << str(expected)
      << (tol > 0 ? " (within " + str(tol) + ")" : " exactly") << " [" << why << "]";
}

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

}  // namespace
}  // namespace shadelab::texture_test

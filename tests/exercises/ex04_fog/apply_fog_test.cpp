// EX4.3 applyFog: f Cr + (1 - f) Cf for red, green and blue; alpha unchanged.
#include <gtest/gtest.h>

#include "fog_support.h"

namespace shadelab::fog_test {
namespace {

void expectFogged(const Ex04Table& ex04, const Color4& color, const Color4& fog, float f, const std::string& why) {
  const Color4 got = ex04.applyFog(color, fog, f);
  for (int i = 0; i < 4; ++i) {
    const double expected =
        i == 3 ? double(color.a) : double(f) * double(color[i]) + (1.0 - double(f)) * double(fog[i]);
    const double tolerance = 4 * kEps * (std::fabs(color[i]) + std::fabs(fog[i])) + 1e-7;
    EXPECT_NEAR(got[i], expected, tolerance)
        << "applyFog(color (" << color.r << ", " << color.g << ", " << color.b << ", " << color.a << "), fog ("
        << fog.r << ", " << fog.g << ", " << fog.b << ", " << fog.a << "), f = " << f << "): component " << i
        << " [" << why << "]";
  }
}

EX04_TEST(EX4_3_applyFog, FactorOneKeepsTheColorZeroGivesTheFog) {
  const Color4 red(0.9f, 0.1f, 0.2f, 1), grey(0.5f, 0.55f, 0.6f, 1);
  expectFogged(ex04, red, grey, 1, "f = 1: no fog");
  expectFogged(ex04, red, grey, 0, "f = 0: the fog color");
}

EX04_TEST(EX4_3_applyFog, TheFactorWeighsTheObjectsColor) {
  expectFogged(ex04, {1, 0, 0, 1}, {0, 0, 1, 1}, 0.25f, "a quarter red, three quarters blue");
  expectFogged(ex04, {0.2f, 0.4f, 0.6f, 1}, {1, 1, 1, 1}, 0.5f, "halfway to white");
}

EX04_TEST(EX4_3_applyFog, AlphaIsTheColorsNotTheFogs) {
  expectFogged(ex04, {1, 1, 1, 0.25f}, {0, 0, 0, 1}, 0.5f, "the fragment's alpha 0.25 stays");
  expectFogged(ex04, {1, 1, 1, 1}, {0, 0, 0, 0}, 0, "all fog, still alpha 1");
}

EX04_TEST(EX4_3_applyFog, NoClampingHere) {
  expectFogged(ex04, {2, -1, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}, 0.5f, "out-of-range colors blend as they are");
}

}  // namespace
}  // namespace shadelab::fog_test

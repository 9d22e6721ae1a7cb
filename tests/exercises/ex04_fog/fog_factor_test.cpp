// EX4.2 fogFactor: linear, exp and exp2, clamped to [0, 1]; Mesa's value when
// end == start.
#include <gtest/gtest.h>

#include <random>
#include <tuple>
#include <vector>

#include "fog_support.h"

namespace shadelab::fog_test {
namespace {

EX04_TEST(EX4_2_fogFactor, LinearFallsFromStartToEnd) {
  const Fog f = linearFog(2, 10);
  expectFactor(ex04, f, 2, "c = start: no fog yet (1)");
  expectFactor(ex04, f, 6, "halfway: 0.5");
  expectFactor(ex04, f, 8, "(10 - 8) / 8 = 0.25");
  expectFactor(ex04, f, 10, "c = end: all fog (0)");
}

EX04_TEST(EX4_2_fogFactor, LinearIsClampedOutsideItsRange) {
  const Fog f = linearFog(2, 10);
  expectFactor(ex04, f, 0, "nearer than start: 1.25 clamped to 1");
  expectFactor(ex04, f, 0.5f, "nearer than start: clamped to 1");
  expectFactor(ex04, f, 50, "beyond end: -5 clamped to 0");
  expectFactor(ex04, f, 1e30f, "very far: clamped to 0");
}

EX04_TEST(EX4_2_fogFactor, LinearWithStartBeyondEndIsReversed) {
  const Fog f = linearFog(10, 2);  // fog near the eye, clear far away
  expectFactor(ex04, f, 2, "c = end: 0");
  expectFactor(ex04, f, 4, "(2 - 4) / (2 - 10) = 0.25");
  expectFactor(ex04, f, 20, "beyond start: clamped to 1");
}

EX04_TEST(EX4_2_fogFactor, LinearWithEndEqualToStartIsMesasStep) {
  // Undefined by the formula; Mesa takes the multiplier of c as 1: f = clamp(c - end).
  const Fog f = linearFog(5, 5);
  expectFactor(ex04, f, 1, "nearer than end: clamp(1 - 5) = 0");
  expectFactor(ex04, f, 5, "at end: 0");
  expectFactor(ex04, f, 5.25f, "just beyond: 0.25");
  expectFactor(ex04, f, 100, "far beyond: 1");
  const float got = ex04.fogFactor(f, 5);
  EXPECT_FALSE(std::isnan(got)) << "fogFactor(end == start, c = end) must not divide 0 by 0";
}

EX04_TEST(EX4_2_fogFactor, ExpAndExp2) {
  for (float d : {0.05f, 0.12f, 1.0f, 3.0f})
    for (float c : {0.0f, 0.5f, 1.0f, 2.0f, 7.5f, 20.0f}) {
      expectFactor(ex04, expFog(FogMode::Exp, d), c, "e^(-d c)");
      expectFactor(ex04, expFog(FogMode::Exp2, d), c, "e^(-(d c)^2)");
    }
}

EX04_TEST(EX4_2_fogFactor, Exp2IsSquaredNotDoubled) {
  // d c = 0.5: exp gives 0.607, exp2 0.779, e^(-2 d c) would be 0.368.
  expectFactor(ex04, expFog(FogMode::Exp2, 0.25f), 2, "(d c)^2 = 0.25");
  expectFactor(ex04, expFog(FogMode::Exp2, 2), 1, "(d c)^2 = 4: 0.018");
}

EX04_TEST(EX4_2_fogFactor, ExtremeDensities) {
  for (FogMode m : {FogMode::Exp, FogMode::Exp2}) {
    expectFactor(ex04, expFog(m, 0), 1e30f, "density 0: no fog at any distance");
    expectFactor(ex04, expFog(m, 1e6f), 1, "density 1e6: all fog");
    expectFactor(ex04, expFog(m, 1e20f), 1e20f, "(d c)^2 overflows float: still 0, not NaN");
    expectFactor(ex04, expFog(m, 1e-20f), 1e-20f, "vanishing d c: 1");
  }
}

// Over many random inputs, every mode: the result is always a number in [0, 1],
// and as the contract says.
EX04_TEST(EX4_2_fogFactor, RandomInputsStayInZeroToOne) {
  std::mt19937 random(404);
  std::uniform_real_distribution<float> distance(0, 50), density(0, 2), bound(-5, 40);
  std::vector<std::tuple<Fog, float>> calls;
  for (int i = 0; i < 3000; ++i) {
    const FogMode mode = static_cast<FogMode>(i % 3);
    Fog f = mode == FogMode::Linear ? linearFog(bound(random), bound(random)) : expFog(mode, density(random));
    calls.emplace_back(f, distance(random));
  }
  const std::vector<float> got = unit::callMany(ex04.fogFactor, calls);
  int failures = 0;
  for (std::size_t i = 0; i < calls.size() && failures < 10; ++i) {
    const auto& [f, c] = calls[i];
    const double expected = expectedFactor(f, c);
    const bool ok = got[i] >= 0 && got[i] <= 1 && std::fabs(got[i] - expected) <= factorTolerance(f, c);
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "fogFactor(" << fogText(f) << ", c = " << str(c) << ") returned " << str(got[i])
                    << ", expected " << expected << " in [0, 1]";
    }
  }
}

}  // namespace
}  // namespace shadelab::fog_test

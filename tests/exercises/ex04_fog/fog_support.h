// Shared by the unit tests of exercise 04 (EX4.1-EX4.4), one file per
// function in this folder, built into one program, ex04_unit_tests. As in the
// other exercises (unit_support.h), every function is called through the
// module's table, and the expected values are computed here, in double, from
// the contracts in shadelab/api/ex04_fog.h, never by calling a reference.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "unit_support.h"

namespace shadelab::fog_test {

using ex04::Fog;
using ex04::FogMode;
using Limits = std::numeric_limits<float>;
inline constexpr double kEps = std::numeric_limits<float>::epsilon();

// EX04_TEST(EX4_2_fogFactor, Name) { ... uses `ex04` (const Ex04Table&) ... }
#define EX04_TEST(suite, name) UNIT_TEST(ex04, Ex04Table, (void)0, suite, name)

// Decimal (9 digits) and the exact hex form, as the other exercises print floats.
inline std::string str(float x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g (%a)", static_cast<double>(x), static_cast<double>(x));
  return buffer;
}

inline std::string modeName(FogMode m) {
  return m == FogMode::Linear ? "linear" : m == FogMode::Exp ? "exp" : "exp2";
}

inline std::string fogText(const Fog& f) {
  return "{mode " + modeName(f.mode) + ", density " + str(f.density) + ", start " + str(f.start) + ", end " +
         str(f.end) + "}";
}

inline Fog linearFog(float start, float end) {
  Fog f;
  f.mode = FogMode::Linear;
  f.start = start;
  f.end = end;
  return f;
}

inline Fog expFog(FogMode mode, float density) {
  Fog f;
  f.mode = mode;
  f.density = density;
  return f;
}

// The contract's factor, in double, before clamping.
inline double unclampedFactor(const Fog& f, double c) {
  switch (f.mode) {
    case FogMode::Linear:
      return f.end == f.start ? c - f.end : (double(f.end) - c) / (double(f.end) - double(f.start));
    case FogMode::Exp: return std::exp(-double(f.density) * c);
    case FogMode::Exp2: return std::exp(-std::pow(double(f.density) * c, 2));
  }
  return 1;
}

inline double expectedFactor(const Fog& f, double c) { return std::clamp(unclampedFactor(f, c), 0.0, 1.0); }

// How far a correct float implementation may land from the exact factor: a
// few roundings of its inputs' size. Linear fog may be written as
// (end - c) / (end - start) or, as Mesa does, c * k + end * (-k) with
// k = -1 / (end - start), whose roundings scale with (|end| + |c|) / |end - start|;
// exp and exp2 may use exp, exp2 or pow, whose argument rounds relative to its size.
inline double factorTolerance(const Fog& f, double c) {
  switch (f.mode) {
    case FogMode::Linear: {
      const double span = std::fabs(double(f.end) - double(f.start));
      return 1e-6 + 8 * kEps * (std::fabs(f.end) + std::fabs(c) + std::fabs(f.start)) / (span == 0 ? 1 : span);
    }
    case FogMode::Exp:
    case FogMode::Exp2: {
      const double argument = -std::log(std::max(unclampedFactor(f, c), 1e-300));
      return 1e-6 + 8 * kEps * argument * expectedFactor(f, c);
    }
  }
  return 1e-6;
}

inline void expectFactor(const Ex04Table& ex04, const Fog& f, float c, const std::string& why) {
  const double expected = expectedFactor(f, c);
  const float got = ex04.fogFactor(f, c);
  EXPECT_TRUE(std::fabs(got - expected) <= factorTolerance(f, c))
      << "fogFactor(" << fogText(f) << ", c = " << str(c) << ") returned " << str(got) << ", expected "
      << expected << " (within " << factorTolerance(f, c) << ") [" << why << "]";
}

}  // namespace shadelab::fog_test

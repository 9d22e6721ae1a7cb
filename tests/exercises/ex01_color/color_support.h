// Shared by the unit tests of exercise 01's math track (EX1.5-EX1.8), one
// file per function in this folder, built into one program, ex01_unit_tests.
// They run against the module named by SHADELAB_IMPL (a path), by default
// SHADELAB_UNIT_IMPL (the solutions, or the exercises in a student kit). Every
// function is called through the module's table, exactly as the grader calls it.
//
// A stub that throws NotImplemented fails its tests with "EX1.n name is not
// implemented"; it never aborts the run. Expected values are computed here from
// the contracts in shadelab/api/ex01_color.h, never by calling a reference.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "unit_support.h"

namespace shadelab::color_test {

using Limits = std::numeric_limits<float>;

// ---- the module under test (unit_support.h) ---------------------------------

// EX01_TEST(EX1_5_floatToUnorm8, Name) { ... uses `ex01` (const Ex01Table&) ... }
#define EX01_TEST(suite, name) UNIT_TEST(ex01, Ex01Table, (void)0, suite, name)

// ---- how failures name their inputs ------------------------------------------

// Decimal (9 digits, enough to tell floats apart) and the exact hex form.
inline std::string str(float x) {
  if (std::isnan(x)) return std::signbit(x) ? "-NaN" : "NaN";
  if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
  if (x == 0.0f) return std::signbit(x) ? "-0.0" : "0.0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g (%a)", static_cast<double>(x), static_cast<double>(x));
  return buffer;
}

inline std::string str(const Color4& c) {
  return "(" + str(c.r) + ", " + str(c.g) + ", " + str(c.b) + ", " + str(c.a) + ")";
}

inline std::string str(const Vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }

}  // namespace shadelab::color_test

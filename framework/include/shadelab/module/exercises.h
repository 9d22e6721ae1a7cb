// Framework internals: students need not read this.
// Every exercise, declared once: X(number, ns, Table, FUNCTIONS) where ns is
// the API namespace (shadelab::ns), Table its function table and FUNCTIONS
// the X-macro list of its functions (shadelab/module/exNN_table.h). A new
// exercise is one line here plus its exNN_table.h, contract and sources.
#pragma once

#include "shadelab/module/ex01_table.h"
#include "shadelab/module/ex02_table.h"
#include "shadelab/module/ex03_table.h"
#include "shadelab/module/ex04_table.h"

#include <cstddef>

namespace shadelab {
// Bounds of the fixed-size arrays indexed by exercise and function position
// (unit-test server, call recorder, call tracer).
inline constexpr std::size_t kMaxExercises = 16, kMaxFunctionsPerExercise = 64;
}  // namespace shadelab

#define SHADELAB_EXERCISES(X)                            \
  X(1, ex01, Ex01Table, SHADELAB_EX01_FUNCTIONS)         \
  X(2, ex02, Ex02Table, SHADELAB_EX02_FUNCTIONS)         \
  X(3, ex03, Ex03Table, SHADELAB_EX03_FUNCTIONS)         \
  X(4, ex04, Ex04Table, SHADELAB_EX04_FUNCTIONS)

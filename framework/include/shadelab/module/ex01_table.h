// Framework internals: students need not read this.
// Exercise 01's functions, declared once: the table through which the host
// calls a module, the module's entry (framework/module/ex01_entry.cpp), the
// unit-test proxy (shadelab/module/remote.h) and the list of tags all come
// from SHADELAB_EX01_FUNCTIONS. Add a function here and in its contract header.
#pragma once

#include "shadelab/api/ex01_color.h"

// X(tag, name, track): track Gl = it issues GL calls (graded by scenes only),
// Math = plain C++ (graded by scenes and by unit tests).
#define SHADELAB_EX01_FUNCTIONS(X)    \
  X(EX1_1, drawParallelogram, Gl)     \
  X(EX1_2, drawColoredMesh3f, Gl)     \
  X(EX1_3, drawColoredMesh3ub, Gl)    \
  X(EX1_4, setShadeModel, Gl)         \
  X(EX1_5, floatToUnorm8, Math)       \
  X(EX1_6, unorm8ToFloat, Math)       \
  X(EX1_7, provokingVertex, Math)     \
  X(EX1_8, interpolateSmooth, Math)

namespace shadelab {

struct Ex01Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex01::name) name = nullptr;
  SHADELAB_EX01_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex01Table* shadelab_ex01_table();

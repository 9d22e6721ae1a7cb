// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-02 functions,
// made from SHADELAB_EX02_FUNCTIONS (see ex01_table.h).
#pragma once

#include "shadelab/api/ex02_lighting.h"  // SHADELAB_EX02_FUNCTIONS, at its end

namespace shadelab {

struct Ex02Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex02::name) name = nullptr;
  SHADELAB_EX02_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex02Table* shadelab_ex02_table();

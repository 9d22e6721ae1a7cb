// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-03 functions,
// made from SHADELAB_EX03_FUNCTIONS (see ex01_table.h).
#pragma once

#include "shadelab/api/ex03_texture.h"  // SHADELAB_EX03_FUNCTIONS, at its end

namespace shadelab {

struct Ex03Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex03::name) name = nullptr;
  SHADELAB_EX03_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex03Table* shadelab_ex03_table();

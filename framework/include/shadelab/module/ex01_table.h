// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-01 functions,
// made from SHADELAB_EX01_FUNCTIONS (the list at the end of the contract
// header), as are the module's entry (framework/module/tables_entry.cpp), the
// unit-test proxy (shadelab/module/remote.h) and the call recorder.
#pragma once

#include "shadelab/api/ex01_color.h"  // SHADELAB_EX01_FUNCTIONS, at its end

namespace shadelab {

struct Ex01Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex01::name) name = nullptr;
  SHADELAB_EX01_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex01Table* shadelab_ex01_table();

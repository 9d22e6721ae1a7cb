// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-04 functions,
// made from SHADELAB_EX04_FUNCTIONS (the list at the end of the contract
// header), as are the module's entry (framework/module/tables_entry.cpp), the
// unit-test proxy (shadelab/module/remote.h) and the call recorder.
#pragma once

#include "shadelab/api/ex04_fog.h"  // SHADELAB_EX04_FUNCTIONS, at its end

namespace shadelab {

struct Ex04Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex04::name) name = nullptr;
  SHADELAB_EX04_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex04Table* shadelab_ex04_table();

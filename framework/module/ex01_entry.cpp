// Framework internals: compiled into every implementation module.
// The table is filled by name from SHADELAB_EX01_FUNCTIONS, so two functions
// of the same signature can never land in each other's slot.
#include "shadelab/module/ex01_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex01Table* shadelab_ex01_table() {
  static const shadelab::Ex01Table table = [] {
    shadelab::Ex01Table t;
#define SHADELAB_TABLE_ENTRY(tag, name, track) t.name = &shadelab::ex01::name;
    SHADELAB_EX01_FUNCTIONS(SHADELAB_TABLE_ENTRY)
#undef SHADELAB_TABLE_ENTRY
    return t;
  }();
  return &table;
}

// Framework internals: compiled into every implementation module.
// The table is filled by name from SHADELAB_EX03_FUNCTIONS, so two functions
// of the same signature can never land in each other's slot.
#include "shadelab/module/ex03_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex03Table* shadelab_ex03_table() {
  static const shadelab::Ex03Table table = [] {
    shadelab::Ex03Table t;
#define SHADELAB_TABLE_ENTRY(tag, name, track) t.name = &shadelab::ex03::name;
    SHADELAB_EX03_FUNCTIONS(SHADELAB_TABLE_ENTRY)
#undef SHADELAB_TABLE_ENTRY
    return t;
  }();
  return &table;
}

// Framework internals: compiled into every implementation module.
// The table is filled by name from SHADELAB_EX02_FUNCTIONS, so two functions
// of the same signature can never land in each other's slot.
#include "shadelab/module/ex02_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex02Table* shadelab_ex02_table() {
  static const shadelab::Ex02Table table = [] {
    shadelab::Ex02Table t;
#define SHADELAB_TABLE_ENTRY(tag, name, track) t.name = &shadelab::ex02::name;
    SHADELAB_EX02_FUNCTIONS(SHADELAB_TABLE_ENTRY)
#undef SHADELAB_TABLE_ENTRY
    return t;
  }();
  return &table;
}

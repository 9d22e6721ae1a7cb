// Framework internals: compiled into every implementation module.
// Every exercise's table entry point, shadelab_exNN_table(), made from the
// declarations (shadelab/module/exercises.h). Tables are filled by name, so
// two functions of the same signature can never land in each other's slot.
#include "shadelab/module/exercises.h"

#define SHADELAB_TABLE_ENTRY(tag, name, track) t.name = &api::name;
#define SHADELAB_TABLE_ENTRY_POINT(number, ns, Table, FUNCTIONS)                                            \
  extern "C" __attribute__((visibility("default"))) const shadelab::Table* shadelab_##ns##_table() {        \
    static const shadelab::Table table = [] {                                                               \
      namespace api = shadelab::ns;                                                                         \
      shadelab::Table t;                                                                                    \
      FUNCTIONS(SHADELAB_TABLE_ENTRY)                                                                       \
      return t;                                                                                             \
    }();                                                                                                    \
    return &table;                                                                                          \
  }
SHADELAB_EXERCISES(SHADELAB_TABLE_ENTRY_POINT)

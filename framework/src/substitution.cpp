// Framework internals: students need not read this.
// Implementation::substitute: one table entry at a time taken from another
// module (the reference solutions), so that re-rendering a failing scene shows
// which of the student's functions the failure comes from. Made from the
// declarations (SHADELAB_EXnn_FUNCTIONS), like the call recorder.
#include "shadelab/implementation.h"
#include "shadelab/module/exercises.h"

#include <algorithm>

namespace shadelab {

namespace {

// A table of the module's own entries with some of the donor's, kept for the
// life of the process (one substituting Implementation per process).
template <typename Table>
Table* substitutedTable(const Table& module) {
  static Table table;
  table = module;
  return &table;
}

}  // namespace

void Implementation::substitute(std::unique_ptr<Implementation> donor, const std::vector<std::string>& functions) {
  const std::vector<std::string> declared = declaredFunctions();
  for (const std::string& f : functions)
    if (std::find(declared.begin(), declared.end(), f) == declared.end())
      throw ImplementationError("cannot substitute \"" + f + "\": no such declared function");
  const auto wanted = [&](std::size_t position) {
    return std::find(functions.begin(), functions.end(), declared[position]) != functions.end();
  };
  std::size_t position = 0;
#define SHADELAB_SUBSTITUTE_ENTRY(tag, name, track) \
  if (wanted(position++)) table->name = from.name;
#define SHADELAB_SUBSTITUTE_TABLE(number, ns, Table, FUNCTIONS) \
  {                                                             \
    Table* table = substitutedTable(*ns##_);                    \
    const Table& from = *donor->ns##_;                          \
    FUNCTIONS(SHADELAB_SUBSTITUTE_ENTRY)                        \
    ns##_ = table;                                              \
  }
  SHADELAB_EXERCISES(SHADELAB_SUBSTITUTE_TABLE)
#undef SHADELAB_SUBSTITUTE_TABLE
#undef SHADELAB_SUBSTITUTE_ENTRY
  donor_ = std::move(donor);
}

}  // namespace shadelab

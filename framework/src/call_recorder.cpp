// Framework internals: students need not read this.
// Implementation::recordCalls: each table entry is replaced by a trampoline
// that marks its function as called and calls the module's own entry. Made
// from the declarations (SHADELAB_EXnn_FUNCTIONS), so a new function is
// recorded without new code.
#include "shadelab/implementation.h"
#include "shadelab/module/exercises.h"

#include <dlfcn.h>

#include <array>
#include <atomic>
#include <cstdint>

namespace shadelab {

namespace {

std::array<std::array<std::atomic<bool>, kMaxFunctionsPerExercise>, kMaxExercises> g_called{};

template <typename Table>
const Table* g_module = nullptr;

using TracedCall = bool (*)(std::size_t exercise, std::size_t index);
std::atomic<TracedCall> g_traced{nullptr};  // the module's own table, which the trampolines call

template <std::uint8_t Exercise, std::uint8_t Index, typename Table, auto Field, typename F>
struct Trampoline;

template <std::uint8_t Exercise, std::uint8_t Index, typename Table, auto Field, typename R, typename... A>
struct Trampoline<Exercise, Index, Table, Field, R (*)(A...)> {
  static R call(A... args) {
    g_called[Exercise][Index].store(true, std::memory_order_relaxed);
    return (g_module<Table>->*Field)(args...);
  }
};

// "EX2_10" -> "EX2.10 name"
std::string tagOf(const char* tag, const char* name) {
  std::string t = tag;
  if (const auto at = t.find('_'); at != std::string::npos) t[at] = '.';
  return t + " " + name;
}

#define SHADELAB_RECORD_INDEX(tag, name, track) name,
#define SHADELAB_RECORD_ENTRY(tag, name, track)                                                             \
  t.name = &Trampoline<kExercise, static_cast<std::uint8_t>(Index::name), Table, &Table::name,             \
                       decltype(&api::name)>::call;
#define SHADELAB_RECORD_FILL(number, ns, TableType, FUNCTIONS)                \
  const TableType* recording(const TableType* module) {                       \
    using Table = TableType;                                                  \
    constexpr std::uint8_t kExercise = number;                                \
    namespace api = shadelab::ns;                                             \
    enum class Index : std::uint8_t { FUNCTIONS(SHADELAB_RECORD_INDEX) };     \
    static Table t;                                                           \
    g_module<Table> = module;                                                 \
    FUNCTIONS(SHADELAB_RECORD_ENTRY)                                          \
    return &t;                                                                \
  }
SHADELAB_EXERCISES(SHADELAB_RECORD_FILL)
#undef SHADELAB_RECORD_FILL
#undef SHADELAB_RECORD_ENTRY
#undef SHADELAB_RECORD_INDEX

}  // namespace

void Implementation::recordCalls() {
  // A traced module (the solutions for `refs update`) reports the helpers too.
  g_traced = reinterpret_cast<TracedCall>(dlsym(handle_, "shadelab_take_traced_call"));
#define SHADELAB_RECORD_TABLE(number, ns, Table, FUNCTIONS) ns##_ = recording(ns##_);
  SHADELAB_EXERCISES(SHADELAB_RECORD_TABLE)
#undef SHADELAB_RECORD_TABLE
}

std::vector<std::string> Implementation::takeCalls() {
  std::vector<std::string> calls;
  std::size_t index = 0, position = 0;
  // A traced module (call_trace_entry.cpp) also says which functions it entered.
  const auto traced = g_traced.load();
#define SHADELAB_TAKE_CALL(tag, name, track)                                                 \
  if (g_called[exercise][index].exchange(false) | (traced && traced(position, index)))       \
    calls.push_back(tagOf(#tag, #name));                                                     \
  ++index;
#define SHADELAB_TAKE_EXERCISE(number, ns, Table, FUNCTIONS) \
  {                                                          \
    const std::size_t exercise = number;                     \
    index = 0;                                               \
    FUNCTIONS(SHADELAB_TAKE_CALL)                            \
    ++position;                                              \
  }
  SHADELAB_EXERCISES(SHADELAB_TAKE_EXERCISE)
#undef SHADELAB_TAKE_EXERCISE
#undef SHADELAB_TAKE_CALL
  return calls;
}

std::vector<std::string> declaredFunctions() {
  std::vector<std::string> all;
#define SHADELAB_DECLARED_FUNCTION(tag, name, track) all.push_back(tagOf(#tag, #name));
#define SHADELAB_DECLARED_EXERCISE(number, ns, Table, FUNCTIONS) FUNCTIONS(SHADELAB_DECLARED_FUNCTION)
  SHADELAB_EXERCISES(SHADELAB_DECLARED_EXERCISE)
#undef SHADELAB_DECLARED_EXERCISE
#undef SHADELAB_DECLARED_FUNCTION
  return all;
}

}  // namespace shadelab

// Framework internals: compiled only into the traced solutions module
// (solutions/CMakeLists.txt, built with -finstrument-functions). GCC calls
// __cyg_profile_func_enter at the entry of every function of the solutions'
// sources; this marks the declared functions (SHADELAB_EXnn_FUNCTIONS) among
// them, so that `refs update` records every function a scene calls, the
// helpers shade() is built from included, not only the ones the framework
// calls through the tables (Implementation::recordCalls).
#include "shadelab/module/exercises.h"

#include <atomic>
#include <cstddef>
#include <vector>

namespace {

#define SHADELAB_TRACE_ADDRESS(tag, name, track) reinterpret_cast<void*>(&api::name),
#define SHADELAB_TRACE_EXERCISE(number, ns, Table, FUNCTIONS) \
  []() {                                                      \
    namespace api = shadelab::ns;                             \
    return std::vector<void*>{FUNCTIONS(SHADELAB_TRACE_ADDRESS)}; \
  }(),

__attribute__((no_instrument_function)) const std::vector<std::vector<void*>>& declared() {
  static const std::vector<std::vector<void*>> all = {SHADELAB_EXERCISES(SHADELAB_TRACE_EXERCISE)};
  return all;
}
#undef SHADELAB_TRACE_EXERCISE
#undef SHADELAB_TRACE_ADDRESS

std::atomic<bool> g_entered[shadelab::kMaxExercises][shadelab::kMaxFunctionsPerExercise];

}  // namespace

extern "C" {

// The module is linked -Bsymbolic-functions: its calls bind here, not to
// glibc's no-op hooks of the same name.
__attribute__((no_instrument_function)) void __cyg_profile_func_enter(void* function, void*) {
  const auto& all = declared();
  for (std::size_t e = 0; e < all.size(); ++e)
    for (std::size_t i = 0; i < all[e].size(); ++i)
      if (all[e][i] == function) g_entered[e][i].store(true, std::memory_order_relaxed);
}

__attribute__((no_instrument_function)) void __cyg_profile_func_exit(void*, void*) {}

// Whether function `index` of the `exercise`-th declared exercise (0-based,
// SHADELAB_EXERCISES order) was entered since the last call; forgets it.
__attribute__((visibility("default"), no_instrument_function)) bool shadelab_take_traced_call(std::size_t exercise,
                                                                                            std::size_t index) {
  return exercise < shadelab::kMaxExercises && index < shadelab::kMaxFunctionsPerExercise &&
         g_entered[exercise][index].exchange(false);
}

}  // extern "C"

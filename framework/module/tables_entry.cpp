// Framework internals: compiled into every implementation module.
// Every exercise's table entry point, shadelab_exNN_table(), made from the
// declarations (shadelab/module/exercises.h). Tables are filled by name, so
// two functions of the same signature can never land in each other's slot.
//
// A function the sources do not define is a stub too (see the weak
// declarations below).
//
// SHADELAB_STUBBED_EXERCISES (a bit mask, bit N for exercise N; default none)
// fills those exercises' tables with stubs that throw NotImplemented, the
// same as the exercise's own stub file, and refers to none of their
// functions: the viewer links a module without a source that did not compile
// (docs/viewer.md, "A file that does not compile").
#include "shadelab/module/exercises.h"

#include <algorithm>
#include <cstddef>
#include <string>

#ifndef SHADELAB_STUBBED_EXERCISES
#define SHADELAB_STUBBED_EXERCISES 0u
#endif

namespace {

// A function's tag and name as a template argument: "EX2_1 reflect".
template <std::size_t N>
struct FunctionName {
  char text[N];
  constexpr FunctionName(const char (&s)[N]) { std::copy_n(s, N, text); }
};

// `absent`: stands in for a function the sources do not define.
template <FunctionName name, typename Pointer, bool absent = false>
struct Stub;

template <FunctionName name, typename R, typename... Args, bool absent>
struct Stub<name, R (*)(Args...), absent> {
  static R call(Args...) {
    std::string function = name.text;  // the stubs' spelling: "EX2.1 reflect"
    function[function.find('_')] = '.';
    throw shadelab::NotImplemented(function, absent);
  }
};

constexpr bool stubbed(unsigned number) { return ((SHADELAB_STUBBED_EXERCISES) >> number) & 1u; }

}  // namespace

// Every function referred to weakly: a module whose sources lack a definition
// (a file from before the function was added, a function deleted or declared
// with another signature) still loads, and only that function's slot is a
// stub, so only the scenes and unit tests that call it say "not implemented"
// (docs/architecture.md §2). A strong undefined reference made dlopen refuse
// the whole module, and every scene of the submission failed.
#define SHADELAB_WEAK_DECLARATION(tag, name, track) __attribute__((weak)) decltype(name) name;
#define SHADELAB_WEAK_DECLARATIONS(number, ns, Table, FUNCTIONS) \
  namespace shadelab::ns {                                        \
  FUNCTIONS(SHADELAB_WEAK_DECLARATION)                            \
  }
SHADELAB_EXERCISES(SHADELAB_WEAK_DECLARATIONS)

// In a stubbed exercise the other branch is discarded: it odr-uses nothing, so
// the module needs none of that exercise's definitions.
#define SHADELAB_TABLE_ENTRY(tag, name, track)                                              \
  if constexpr (kStubbed) t.name = &Stub<#tag " " #name, decltype(&api::name)>::call;       \
  else t.name = &api::name != nullptr ? &api::name : &Stub<#tag " " #name, decltype(&api::name), true>::call;
#define SHADELAB_TABLE_ENTRY_POINT(number, ns, Table, FUNCTIONS)                                            \
  extern "C" __attribute__((visibility("default"))) const shadelab::Table* shadelab_##ns##_table() {        \
    static const shadelab::Table table = [] {                                                               \
      namespace api = shadelab::ns;                                                                         \
      constexpr bool kStubbed = stubbed(number);                                                            \
      shadelab::Table t;                                                                                    \
      FUNCTIONS(SHADELAB_TABLE_ENTRY)                                                                       \
      return t;                                                                                             \
    }();                                                                                                    \
    return &table;                                                                                          \
  }
SHADELAB_EXERCISES(SHADELAB_TABLE_ENTRY_POINT)

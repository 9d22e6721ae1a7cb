// Shared by the exercise unit tests: the tables under test, found once, and a
// guard that turns a stub's NotImplemented into one clear failure.
//
// Two ways to reach the functions, with the same assertions:
// - in process (students, CI): the module at SHADELAB_IMPL, else SHADELAB_UNIT_IMPL,
//   loaded with dlopen;
// - through the proxy (the grader, SHADELAB_UNIT_SERVER set): this program
//   never loads student code; each call goes to a sandboxed server and its
//   answer comes back as bytes (shadelab/module/remote.h). The verdict, this
//   program's report, is then written by trusted code only.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "shadelab/implementation.h"
#include "shadelab/module/remote.h"

namespace unit {

// SHADELAB_IMPL (a path) if set, else SHADELAB_UNIT_IMPL: the solutions, or the
// exercises in a student kit.
inline std::filesystem::path modulePath() {
  const char* env = std::getenv("SHADELAB_IMPL");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env)
                                        : std::filesystem::path(SHADELAB_UNIT_IMPL);
}

// Found once, on first use (not during test discovery). The tables are null
// with `error` set when the module cannot be loaded.
struct Loaded {
#define UNIT_TABLE_POINTER(number, ns, Table, FUNCTIONS) const shadelab::Table* ns = nullptr;
  SHADELAB_EXERCISES(UNIT_TABLE_POINTER)
#undef UNIT_TABLE_POINTER
  bool remote = false;
  std::unique_ptr<shadelab::Implementation> impl;
  std::string error;
  std::string where() const { return remote ? std::string("the unit-test server") : modulePath().string(); }
};

inline const Loaded& loaded() {
  static const Loaded result = [] {
    Loaded l;
    try {
      if ((l.remote = shadelab::remote::configureServerFromEnvironment())) {
        const auto& proxy = shadelab::remote::proxyTables();
#define UNIT_TABLE_FROM_PROXY(number, ns, Table, FUNCTIONS) l.ns = &proxy.ns;
        SHADELAB_EXERCISES(UNIT_TABLE_FROM_PROXY)
#undef UNIT_TABLE_FROM_PROXY
      } else {
        l.impl = shadelab::Implementation::load(modulePath());
#define UNIT_TABLE_FROM_MODULE(number, ns, Table, FUNCTIONS) l.ns = &l.impl->ns();
        SHADELAB_EXERCISES(UNIT_TABLE_FROM_MODULE)
#undef UNIT_TABLE_FROM_MODULE
      }
    } catch (const std::exception& e) {
      l.error = e.what();
    }
    return l;
  }();
  return result;
}

// The marker the grader looks for (grader/src/grading/unit_tests.cpp): the call never
// came back properly, so the whole group scores 0 as a crash or a timeout.
inline constexpr const char* kServerFailure = "[unit-test server] ";

// Runs one test body against one of the tables. A NotImplemented thrown by
// the module skips the test, naming the function (a student's kit shows what
// is still to do, apart from what is wrong; the grader scores a skipped test
// as "not implemented", 0 points); any other exception is one failure naming
// the test's tag. Assertions inside work as usual.
template <typename Table, typename Body>
void runGuarded(const char* tag, const Table* Loaded::*table, Body body) {
  const Loaded& l = loaded();
  ASSERT_TRUE(l.*table != nullptr) << "cannot load " << l.where() << ": " << l.error;
  if (l.remote) shadelab::remote::enterGroup(tag);
  try {
    body(*(l.*table));
  } catch (const shadelab::NotImplemented& e) {
    GTEST_SKIP() << e.function() << " is not implemented";
  } catch (const shadelab::remote::CallFailed& e) {
    ADD_FAILURE() << kServerFailure << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << tag << " threw an exception: " << e.what();
  } catch (...) {
    ADD_FAILURE() << tag << " threw an exception that is not a std::exception";
  }
}

// UNIT_TEST(ex02, Ex02Table, reseed(), EX2_1_reflect, Name) { ... uses `ex02` ... }: one test
// of an exercise's table, its body run by runGuarded after `before` (each exercise's EXnn_TEST).
#define UNIT_TEST(ns, Table, before, suite, name)                       \
  void suite##_##name##_Body(const shadelab::Table& ns);                \
  TEST(suite, name) {                                                   \
    before;                                                             \
    unit::runGuarded(#suite, &unit::Loaded::ns, suite##_##name##_Body); \
  }                                                                     \
  void suite##_##name##_Body(const shadelab::Table& ns)

// Calls f once per argument list, in order, and returns the results: in
// process a plain loop; through the proxy one round trip for all of them
// (a sweep of 300,000 calls would otherwise wait on 600,000 wake-ups).
// Exceptions are those of the loop: the first call that throws ends it.
template <typename R, typename... A>
std::vector<R> callMany(R (*f)(A...), const std::vector<std::tuple<std::remove_cvref_t<A>...>>& calls) {
  using Batched = std::vector<R> (*)(const std::vector<std::tuple<std::remove_cvref_t<A>...>>&);
  if (void* many = shadelab::remote::batchedEntry(reinterpret_cast<const void*>(f)))
    return reinterpret_cast<Batched>(many)(calls);
  std::vector<R> results;
  results.reserve(calls.size());
  for (const auto& c : calls) results.push_back(std::apply(f, c));
  return results;
}

}  // namespace unit

// TEST(EXn_GL_table, EveryEntryIsSet) for one exercise: every function of its
// declaration (shadelab/module/exNN_table.h) has an entry.
#define UNIT_EXPECT_ENTRY(tag, name, track) EXPECT_NE(t->name, nullptr) << #tag " " #name;
#define UNIT_TABLE_TEST(suite, ns, FUNCTIONS)                                   \
  TEST(suite, EveryEntryIsSet) {                                                \
    const unit::Loaded& l = unit::loaded();                                     \
    if (l.remote) GTEST_SKIP() << "the module's own table is in the sandboxed server"; \
    ASSERT_TRUE(l.ns != nullptr) << "cannot load " << l.where() << ": " << l.error; \
    const auto* t = l.ns;                                                       \
    FUNCTIONS(UNIT_EXPECT_ENTRY)                                                \
  }

// Shared by the exercise unit tests: the module under test, loaded once, and a
// guard that turns a stub's NotImplemented into one clear failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "shadelab/implementation.h"

namespace unit {

// SHADELAB_IMPL (a path) if set, else SHADELAB_UNIT_IMPL: the solutions, or the
// exercises in a student kit.
inline std::filesystem::path modulePath() {
  const char* env = std::getenv("SHADELAB_IMPL");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env)
                                        : std::filesystem::path(SHADELAB_UNIT_IMPL);
}

// Loaded once, on first use (not during test discovery). Null with `error` set
// when the module cannot be loaded.
struct Loaded {
  std::unique_ptr<shadelab::Implementation> impl;
  std::string error;
};

inline const Loaded& loaded() {
  static const Loaded result = [] {
    Loaded l;
    try {
      l.impl = shadelab::Implementation::load(modulePath());
    } catch (const std::exception& e) {
      l.error = e.what();
    }
    return l;
  }();
  return result;
}

// Runs one test body against one of the module's tables. A NotImplemented
// thrown by the module skips the test, naming the function (a student's kit
// shows what is still to do, apart from what is wrong; the grader scores a
// skipped test as "not implemented", 0 points); any other exception is one
// failure naming the test's tag. Assertions inside work as usual.
template <typename Table, typename Body>
void runGuarded(const char* tag, const Table& (shadelab::Implementation::*table)() const, Body body) {
  const Loaded& l = loaded();
  ASSERT_TRUE(l.impl != nullptr) << "cannot load " << modulePath() << ": " << l.error;
  try {
    body(((*l.impl).*table)());
  } catch (const shadelab::NotImplemented& e) {
    GTEST_SKIP() << e.function() << " is not implemented";
  } catch (const std::exception& e) {
    ADD_FAILURE() << tag << " threw an exception: " << e.what();
  } catch (...) {
    ADD_FAILURE() << tag << " threw an exception that is not a std::exception";
  }
}

}  // namespace unit

// Points per unit-test group: the exercises' GoogleTest programs
// (build/tests/exNN_unit_tests) run against one implementation module. A group
// is one test suite, named by its task tag (EX2.3_phongSpecular); it is worth
// one point, shared by its tests (docs/grading.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader {

struct UnitGroup {
  std::string exercise;  // "02_lighting"
  std::string name;      // "EX2.3 phongSpecular"
  int tests = 0, passed = 0;
  double points = 0, max_points = 1;
  std::string status;    // "pass", "fail", "not implemented", "crash", "timeout", "error"
  std::string message;   // the first failure, in words
};

// How the programs reach the module's functions (docs/isolation.md, "Unit tests").
enum class UnitIsolation {
  InProcess,  // trusted code (the solutions): the program loads the module itself
  Rlimits,    // through the proxy; the server runs with rlimits (and its own user, as root)
  Bwrap,      // through the proxy; the server runs in the jail (grader/src/isolation/jail.h)
};

struct UnitTestOptions {
  std::filesystem::path tests_dir;  // where exNN_unit_tests are (build/tests)
  std::filesystem::path module;     // the implementation under test
  std::filesystem::path root;       // the repository, to name the exercises
  UnitIsolation isolation = UnitIsolation::Bwrap;
  double timeout_seconds = 180;     // per program run
  double call_timeout_seconds = 5;  // per call through the proxy (the group then scores 0)
  std::vector<std::string> exercises;  // only these exercises' programs ("01_color"); empty: all
};

// Every group of every exercise program found; none when none is built. The
// programs themselves are trusted code: student code runs only in the server.
std::vector<UnitGroup> runUnitTests(const UnitTestOptions& options);

}  // namespace shadelab::grader

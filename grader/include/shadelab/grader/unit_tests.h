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
  std::string status;    // "pass", "fail", "not implemented", "crash", "timeout"
  std::string message;   // the first failure, in words
};

struct UnitTestOptions {
  std::filesystem::path tests_dir;  // where exNN_unit_tests are (build/tests)
  std::filesystem::path module;     // the implementation they load (SHADELAB_IMPL)
  std::filesystem::path root;       // the repository, to name the exercises
  double timeout_seconds = 60;      // per program run
};

// Every group of every exercise program found; none when none is built.
std::vector<UnitGroup> runUnitTests(const UnitTestOptions& options);

}  // namespace shadelab::grader

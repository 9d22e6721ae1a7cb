// Grading: render every selected scene with one implementation (in workers),
// compare with its reference, and score it.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"
#include "shadelab/grader/worker.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace shadelab::grader {

enum class Status {
  Pass,
  Warn,              // passes, but close to the limit: full points, a note
  Fail,
  NotImplemented,
  CompileError,      // batch: the submission did not build
  Error,             // the student's code threw or broke a contract
  Crash,             // the worker died from a signal
  Timeout,
  OutOfMemory,       // the worker ran out of its address-space limit
  MissingReference,
};
const char* toString(Status status);

struct SceneGrade {
  SceneEntry entry;
  std::string title;
  std::vector<std::string> functions;  // what the scene calls, with tags
  Status status = Status::Error;
  std::string message;                 // the reason, in words
  double points = 0, max_points = 0;
  Comparison comparison;
  Tolerance tolerance;
  double render_ms = 0;
  GlInfo gl;
  std::vector<std::string> gl_errors;
  NumericIssues numeric;
  std::map<std::string, std::filesystem::path> files;  // "actual", "expected", "difference"
};

struct GradeOptions {
  std::filesystem::path root;         // the repository (exercises/, solutions/)
  std::string implementation;         // "exercises", "solutions" or a module path, for reports
  WorkerOptions workers;
  std::vector<std::string> patterns;  // scene filters (empty = all)
  bool include_held_out = false;
  std::filesystem::path report_dir;   // images go here (empty = none)
};

struct GradeRun {
  std::string implementation;
  std::vector<SceneGrade> scenes;
  double points = 0, max_points = 0;
  double seconds = 0;
  bool allPassed() const;
};

// Throws SceneError for a malformed scene (bad input, exit code 2).
GradeRun grade(const GradeOptions& options);

}  // namespace shadelab::grader

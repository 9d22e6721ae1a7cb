// Grading: render every selected scene with one implementation (in workers),
// compare with its reference, and score it.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"
#include "shadelab/grader/mistakes.h"
#include "shadelab/grader/terms.h"
#include "shadelab/grader/unit_tests.h"
#include "shadelab/grader/worker.h"

#include <filesystem>
#include <map>
#include <optional>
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

// One lighting term of a failing lit scene: the student's render of that term
// alone against the reference's (terms.h).
struct TermCheck {
  Term term = Term::Diffuse;
  bool rendered = false;     // false: the term render failed (message says why) or has no reference
  bool matches = false;
  double failing_fraction = 0;
  int max_error = 0;
  std::string message;
};

// Which of the student's functions a failing scene's error comes from (localise.h).
struct Localisation {
  // Replaced by the reference's, these (one, or a pair) make the scene pass.
  std::vector<std::string> fixed_by;
  bool substitution_tried = false;
  std::vector<std::string> failing_units;  // the scene's tasks whose unit tests fail
  std::string look_at;                     // the task to look at first ("" = unknown)
  std::string explanation;                 // in words, for the reports
};

struct SceneGrade {
  SceneEntry entry;
  std::string title;
  std::vector<std::string> functions;  // what the scene calls, with tags
  CallRoles roles;                     // of those: what it tests, what it also calls
  Status status = Status::Error;
  std::string message;                 // the reason, in words
  double points = 0, max_points = 0;
  Comparison comparison;
  Tolerance tolerance;
  double render_ms = 0;
  double reference_render_ms = 0;  // the solutions' median (refs/timings.json); 0: not measured
  GlInfo gl;
  std::vector<std::string> gl_errors;
  NumericIssues numeric;
  // Looks (EX2.18): the lecture's advice the student's material does not follow
  // (look_hints.h); words only, never points.
  std::vector<std::string> hints;
  std::vector<TermCheck> terms;           // failing lit scenes only
  std::string term_summary;               // which terms differ, in words ("" = no breakdown)
  std::vector<MistakeCandidate> mistake_candidates;  // failing scenes: stored mistake images it resembles
  std::optional<MistakeMatch> mistake;    // failing scenes: the known mistake named (mistake_naming.h)
  Localisation localisation;              // failing scenes
  // "actual", "expected", "difference", "heatmap", "<term>.actual", "<term>.expected"
  std::map<std::string, std::filesystem::path> files;
};

struct GradeOptions {
  std::filesystem::path root;         // the repository (exercises/, solutions/)
  std::string implementation;         // "exercises", "solutions" or a module path, for reports
  WorkerOptions workers;
  std::vector<std::string> patterns;  // scene filters (empty = all)
  bool include_held_out = false;
  std::filesystem::path report_dir;   // images go here (empty = none)
  std::filesystem::path unit_tests_dir;  // run the exercises' unit tests from here too (empty = no)
  // The reference solutions' module: failing scenes are localised by
  // substitution (localise.h). Empty: by the unit tests alone.
  std::filesystem::path reference_module;
  std::vector<std::string> unit_exercises;  // the unit tests of only these exercises; empty: all
};

struct GradeRun {
  std::string implementation;
  std::vector<SceneGrade> scenes;
  std::vector<UnitGroup> unit_groups;  // when asked for: one point per task's test group
  double points = 0, max_points = 0;
  double seconds = 0;
  bool held_out_included = false;
  Isolation isolation = Isolation::Rlimits;  // how student code was isolated (docs/isolation.md)
  int localisation_renders = 0;              // the substitution renders it took
  // Wall seconds per phase ("render", "unit tests", ...): results.json's "timings".
  std::map<std::string, double> phase_seconds;
  std::string machine;                   // where it ran (timing.h's describeMachine)
  std::string reference_timing_machine;  // where the reference render times were measured; "": none known
  bool allPassed() const;
};

// Throws SceneError for a malformed scene (bad input, exit code 2).
GradeRun grade(const GradeOptions& options);

}  // namespace shadelab::grader

// Instructor batch grading (docs/batch.md): every submission in a folder is
// built into a module from its own files, graded on every public and held-out
// scene plus the unit tests, in the sandboxed workers, and recorded in --out.
//   OUT/gradebook.csv                 one row per student, a column per exercise
//   OUT/students/<id>/record.json     the submission's hash, grader version, points
//   OUT/students/<id>/report/         index.html, gradescope.json, results.json, junit.xml
//   OUT/students/<id>/compile.log     the compiler's own words
// Every file is written atomically; a student whose record matches the
// submission's content hash and the grader version is not graded again.
#pragma once

#include "shadelab/grader/worker.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::grader {

struct Shard {
  int index = 1, count = 1;  // --shard i/n: i in [1, n]
};
// "3/8" -> {3, 8}; throws std::invalid_argument with what is expected.
Shard parseShard(const std::string& text);

struct BatchOptions {
  std::filesystem::path root;         // the repository (exercises/, solutions/, framework/include)
  std::filesystem::path submissions;  // a folder of folders, .zip, .tar.gz or .tgz files
  std::filesystem::path out;
  std::filesystem::path build_dir;    // the grader's build (modules/, tests/)
  WorkerOptions workers;              // jobs, timeout, sandbox; module is set per submission
  Shard shard;
  bool unit_tests = true;
  std::vector<std::string> patterns;  // only these scenes (shell patterns); empty: all
};

// Returns 0 when every submission was graded (whatever its points), 2 on bad input.
int runBatch(const BatchOptions& options, std::ostream& out);

// Joins the records of shard folders into `out` (gradebook.csv and students/).
int mergeBatches(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                 std::ostream& log);

// The grader's version in every record: a change regrades everything.
std::string graderVersion();

}  // namespace shadelab::grader

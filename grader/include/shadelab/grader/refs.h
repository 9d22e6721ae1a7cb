// Reference images: made from the solutions by one command, never by hand, and
// stamped with the renderer that made them.
#pragma once

#include "shadelab/grader/worker.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::grader {

struct RefsOptions {
  std::filesystem::path root;
  WorkerOptions workers;  // workers.module = the solutions module
  std::vector<std::string> patterns;
};

// Renders every selected scene (public and held-out) with the solutions and
// writes its reference. Returns the exit code (0 = all written).
int updateReferences(const RefsOptions& options, std::ostream& out);

// Renders again and compares with the stored references: bit-exact when the
// stored one was made by the same renderer, within the scene's tolerance when
// not (and says so). Returns 0 when every reference agrees, 1 otherwise.
int checkReferences(const RefsOptions& options, std::ostream& out);

}  // namespace shadelab::grader

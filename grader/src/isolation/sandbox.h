// The bubblewrap sandbox around the fork-per-scene engine (internal).
#pragma once

#include "shadelab/grader/worker.h"

#include <string>
#include <vector>

namespace shadelab::grader::detail {

// renderInWorkers with Isolation::Bwrap: one sandboxed engine for the whole run.
std::vector<WorkerResult> renderInSandbox(const std::vector<const Scene*>& scenes, const WorkerOptions& options);

// Whether `bwrap` runs here with the flags renderInSandbox uses; `why` says why not.
bool bwrapWorks(std::string& why);

}  // namespace shadelab::grader::detail

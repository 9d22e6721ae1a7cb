// The render engines (internal): one forked engine per job slot with rlimits, a
// timeout and, as root, a user of its own. worker.cpp runs it directly for
// rlimits-only isolation; sandbox.cpp runs it inside bubblewrap.
#pragma once

#include "shadelab/grader/worker.h"

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace shadelab::grader::detail {

struct ForkOptions {
  // Scene slot k runs as user and group uid_base + k (0 = keep the grader's
  // user; set only when the grader is root, and ignored for trusted code). Unique per grading run, so that every process a scene
  // leaves behind can be found and killed, and RLIMIT_NPROC counts per scene.
  std::uint32_t uid_base = 0;
  // The shader cache each untrusted slot starts from (a private copy);
  // empty: none (Mesa compiles every shader).
  std::filesystem::path mesa_cache_seed;
};

// Renders the scenes in one engine per slot (options.jobs), each engine with
// rlimits, scene after scene; a scene that fails badly costs its engine only.
std::vector<WorkerResult> renderForked(const std::vector<const Scene*>& scenes, const WorkerOptions& options,
                                       const ForkOptions& fork_options);

// The users scene slots run as when the grader process `owner` is root.
std::uint32_t uidBaseFor(pid_t owner);

// Where Mesa keeps this user's shader cache (MESA_SHADER_CACHE_DIR, XDG_CACHE_HOME
// or ~/.cache, + mesa_shader_cache); empty when disabled or absent.
std::filesystem::path mesaShaderCache();

}  // namespace shadelab::grader::detail

// Running a trusted tool (compiler, archiver) on untrusted input: no shell, its
// output captured (capped), rlimits and a wall-clock limit (internal).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader::detail {

struct CommandLimits {
  std::filesystem::path cwd;      // empty: the grader's
  double timeout_seconds = 120;
  unsigned long cpu_seconds = 0;  // 0: none
  unsigned long long address_space_bytes = 0, file_size_bytes = 0;
};

struct CommandResult {
  int exit_code = -1;  // -1: killed (timed_out says whether by the time limit)
  int signal = 0;      // the signal that killed it, when one did (not the time limit's)
  bool timed_out = false;
  std::string output;  // stdout and stderr, at most 1 MiB
};

CommandResult runCommand(const std::vector<std::string>& args, const CommandLimits& limits = {});

}  // namespace shadelab::grader::detail

// The jail: one way to run a program on student input or with student code
// (the compiler, the unit-test server), so that it sees only what that step
// needs. docs/isolation.md has the model; the scene engine joins a sandbox of
// its own (sandbox.cpp) built from the same system view (systemView below).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::grader::detail {

struct Jail {
  // Host path -> path inside. Nothing else of the host is visible but the
  // system (/usr and its links, the loader's cache, /etc/alternatives).
  std::vector<std::pair<std::filesystem::path, std::string>> read_only, writable;
  std::vector<std::string> environment;  // NAME=value, besides PATH, HOME=/tmp and LANG=C.UTF-8
  std::string chdir = "/";
  // Limits of the program and everything it starts.
  unsigned long cpu_seconds = 300;
  unsigned long long address_space = 4ull << 30, file_size = 256ull << 20;
  unsigned long processes = 64;  // tasks of its user
  std::uint32_t uid = 0;         // as root: the unprivileged user it runs as (jailUser())
};

// bwrap on the grader's PATH; empty when there is none.
std::filesystem::path bwrapPath();

// A user id of its own for one jailed run (as root): 2^30 + 256 pid + k,
// below 2^31 (bwrap writes uid maps as signed ints) and apart from the scene
// users (2^31 + ...).
std::uint32_t jailUser();

// The command that runs `argv` (paths as seen inside) in the jail:
// prlimit (the limits), setpriv (as root: the unprivileged user, no
// capabilities, no new privileges, killed with its parent), then bwrap
// (fresh mount, pid, net, ipc, uts and user namespaces, --die-with-parent,
// private /tmp, /var/tmp and /dev/shm, an environment from the allow-list).
std::vector<std::string> jailCommand(const Jail& jail, const std::vector<std::string>& argv);

// Only the limits and (as root) the unprivileged user, without bwrap: what
// runs then sees every world-readable file (docs/isolation.md, "Without bubblewrap").
std::vector<std::string> limitsCommand(const Jail& jail, const std::vector<std::string>& argv);

// Kills every process of `uid` (a jail's or a scene's user): a helper that
// becomes that user sends kill(-1, SIGKILL), which reaches exactly those.
void killUserProcesses(std::uint32_t uid);

// The system folders every jail and the scene sandbox see: bwrap arguments.
std::vector<std::string> systemView();

// A fresh folder the jail's user can traverse (0711), in TMPDIR when other
// users can reach it, else in /tmp (--out may sit under a 0700 folder).
std::filesystem::path makeStagingFolder(const std::string& what);
// Makes `file` readable (and executable) by everyone, writable by no one.
void makeReadable(const std::filesystem::path& file, bool executable = false);

// In a process about to run student code without exec'ing (the scene
// children): every environment variable goes but the renderer's own (GL
// backend, Mesa, llvmpipe and loader settings); PATH, HOME and LANG are reset.
// The grader's variables (a CI job's secrets) never reach student code.
void scrubEnvironment();

// Tasks (processes and threads) of a user, as RLIMIT_NPROC counts them.
unsigned long tasksOfUser(uid_t uid);

}  // namespace shadelab::grader::detail

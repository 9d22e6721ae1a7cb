#include "isolation/jail.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

namespace {

// The loader and the compiler follow these from /usr's files (c++ ->
// /etc/alternatives/c++); nothing in them is anyone's secret.
constexpr std::array<const char*, 5> kSystemFiles = {"/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d",
                                                     "/etc/alternatives", "/usr"};
constexpr std::array<const char*, 6> kMergedUsrLinks = {"/bin", "/sbin", "/lib", "/lib64", "/lib32", "/libx32"};

unsigned cpus() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace

fs::path bwrapPath() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "bwrap";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::uint32_t jailUser() {
  static std::atomic<std::uint32_t> next{0};
  const std::uint32_t pid = static_cast<std::uint32_t>(getpid()) % (1u << 22);
  return (1u << 30) + pid * 256u + next++ % 256u;
}

std::vector<std::string> systemView() {
  std::vector<std::string> args;
  std::error_code ec;
  for (const char* path : kSystemFiles)
    if (fs::exists(path, ec)) args.insert(args.end(), {"--ro-bind", path, path});
  for (const char* path : kMergedUsrLinks) {
    if (fs::is_symlink(path, ec)) args.insert(args.end(), {"--symlink", fs::read_symlink(path, ec).string(), path});
    else if (fs::is_directory(path, ec)) args.insert(args.end(), {"--ro-bind", path, path});
  }
  // llvmpipe sizes its thread pool from the online CPUs (glibc reads this).
  if (fs::exists("/sys/devices/system/cpu", ec))
    args.insert(args.end(), {"--ro-bind", "/sys/devices/system/cpu", "/sys/devices/system/cpu"});
  args.insert(args.end(), {"--proc", "/proc", "--dev", "/dev",
                           "--size", std::to_string(1ull << 30), "--tmpfs", "/tmp",
                           "--size", std::to_string(64ull << 20), "--tmpfs", "/dev/shm",
                           "--dir", "/var", "--size", std::to_string(64ull << 20), "--tmpfs", "/var/tmp"});
  return args;
}

namespace {

// env -i, prlimit, then setpriv: the user (as root), no capabilities, no new
// privileges, and SIGKILL when the parent dies (set after the user changes,
// which clears it).
std::vector<std::string> limitsPrefix(const Jail& jail) {
  const bool root = geteuid() == 0;
  // As another user, RLIMIT_NPROC counts that user's every task: leave room.
  const unsigned long processes = root ? jail.processes : tasksOfUser(geteuid()) + jail.processes + 4 * cpus();
  // An environment from the allow-list from the first program on: without
  // bwrap, nothing else would clear the grader's (a CI job's secrets).
  // util-linux's tools, by their Debian paths: the grader's PATH is not trusted to find them.
  std::vector<std::string> cmd = {"/usr/bin/env", "-i", "PATH=/usr/bin:/bin", "HOME=/tmp", "LANG=C.UTF-8"};
  for (const auto& variable : jail.environment) cmd.push_back(variable);
  cmd.insert(cmd.end(), {"/usr/bin/prlimit",
                                  "--cpu=" + std::to_string(jail.cpu_seconds),
                                  "--as=" + std::to_string(jail.address_space),
                                  "--fsize=" + std::to_string(jail.file_size),
                                  "--nproc=" + std::to_string(processes),
                                  "--core=0",
                                  "--",
                                  "/usr/bin/setpriv"});
  if (root) {
    if (jail.uid == 0) throw std::logic_error("a jail run as root needs a user of its own (jailUser())");
    const std::string id = std::to_string(jail.uid);
    cmd.insert(cmd.end(), {"--reuid=" + id, "--regid=" + id, "--clear-groups", "--inh-caps=-all",
                           "--bounding-set=-all"});
  }
  cmd.insert(cmd.end(), {"--no-new-privs", "--pdeathsig=KILL", "--"});
  return cmd;
}

}  // namespace

std::vector<std::string> limitsCommand(const Jail& jail, const std::vector<std::string>& argv) {
  std::vector<std::string> cmd = limitsPrefix(jail);
  cmd.insert(cmd.end(), argv.begin(), argv.end());
  return cmd;
}

void killUserProcesses(std::uint32_t uid) {
  for (int round = 0; round < 2; ++round) {
    const pid_t helper = fork();
    if (helper == 0) {
      if (setresgid(uid, uid, uid) == 0 && setresuid(uid, uid, uid) == 0) kill(-1, SIGKILL);
      _exit(0);
    }
    if (helper > 0) waitpid(helper, nullptr, 0);
  }
}

std::vector<std::string> jailCommand(const Jail& jail, const std::vector<std::string>& argv) {
  std::vector<std::string> cmd = limitsPrefix(jail);
  const fs::path bwrap = bwrapPath();
  if (bwrap.empty()) throw std::runtime_error("no bwrap on PATH (Debian/Ubuntu: apt-get install bubblewrap)");
  cmd.insert(cmd.end(), {bwrap.string(), "--unshare-all", "--unshare-user", "--disable-userns", "--die-with-parent",
                         "--new-session", "--clearenv", "--setenv", "PATH", "/usr/bin:/bin", "--setenv", "HOME",
                         "/tmp", "--setenv", "LANG", "C.UTF-8"});
  for (const auto& variable : jail.environment) {
    const auto eq = variable.find('=');
    if (eq == std::string::npos) continue;
    cmd.insert(cmd.end(), {"--setenv", variable.substr(0, eq), variable.substr(eq + 1)});
  }
  const auto view = systemView();
  cmd.insert(cmd.end(), view.begin(), view.end());
  for (const auto& [host, inside] : jail.read_only) cmd.insert(cmd.end(), {"--ro-bind", host.string(), inside});
  for (const auto& [host, inside] : jail.writable) cmd.insert(cmd.end(), {"--bind", host.string(), inside});
  cmd.insert(cmd.end(), {"--chdir", jail.chdir, "--"});
  cmd.insert(cmd.end(), argv.begin(), argv.end());
  return cmd;
}

namespace {
bool othersMayEnter(const fs::path& folder) {
  std::error_code ec;
  for (fs::path p = fs::absolute(folder, ec); !ec; p = p.parent_path()) {
    struct stat st{};
    if (stat(p.c_str(), &st) != 0 || (st.st_mode & S_IXOTH) == 0) return false;
    if (p == p.root_path()) return true;
  }
  return false;
}
}  // namespace

fs::path makeStagingFolder(const std::string& what) {
  // TMPDIR (batch points it inside --out) when other users can reach it.
  std::error_code ec;
  fs::path base = fs::temp_directory_path(ec);
  if (ec || !othersMayEnter(base)) base = "/tmp";
  std::string pattern = (base / ("shadelab-" + what + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a folder in " + base.string());
  chmod(pattern.c_str(), 0711);  // others may enter to reach what is bound; not list it
  return pattern;
}

void makeReadable(const fs::path& file, bool executable) {
  using P = fs::perms;
  fs::permissions(file, P::owner_read | P::group_read | P::others_read |
                            (executable ? P::owner_exec | P::group_exec | P::others_exec : P::none));
}

void scrubEnvironment() {
  static const std::array<const char*, 8> kept_prefixes = {"SHADELAB_GL", "GALLIUM_", "LP_",  "MESA_",
                                                           "LIBGL_",      "EGL_",     "__EGL", "LD_LIBRARY_PATH"};
  std::vector<std::string> kept;
  for (char** v = environ; v != nullptr && *v != nullptr; ++v)
    for (const char* prefix : kept_prefixes)
      if (std::strncmp(*v, prefix, std::strlen(prefix)) == 0) kept.emplace_back(*v);
  clearenv();
  for (const auto& variable : kept) {
    const auto eq = variable.find('=');
    if (eq != std::string::npos) setenv(variable.substr(0, eq).c_str(), variable.c_str() + eq + 1, 1);
  }
  setenv("PATH", "/usr/bin:/bin", 1);
  setenv("HOME", "/tmp", 1);
  setenv("LANG", "C.UTF-8", 1);
}

unsigned long tasksOfUser(uid_t uid) {
  unsigned long tasks = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    std::ifstream status(entry.path() / "status");
    std::string line;
    bool mine = false;
    while (std::getline(status, line)) {
      if (line.rfind("Uid:", 0) == 0) mine = std::strtoul(line.c_str() + 4, nullptr, 10) == uid;
      if (line.rfind("Threads:", 0) == 0 && mine) tasks += std::strtoul(line.c_str() + 8, nullptr, 10);
    }
  }
  return tasks;
}

}  // namespace shadelab::grader::detail

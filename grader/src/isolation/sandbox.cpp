// The bubblewrap sandbox. One `bwrap` per grading run builds the namespaces
// (mount, network, pid, ipc, uts; a user namespace when not root) around a
// placeholder process; a fork of the grader joins them with setns() and runs
// the fork-per-scene engine (fork_engine.cpp) inside, so that the scenes, already
// loaded (and possibly modified in memory, like the per-term variants), need
// not be sent anywhere and no second program has to start. The images come
// back through a pipe; the trusted parent compares them. docs/isolation.md
// has the model: what is hidden, what each limit is, what happens without bwrap.
#include "isolation/sandbox.h"

#include "isolation/fork_engine.h"
#include "isolation/jail.h"
#include "isolation/result_codec.h"

#include <fcntl.h>
#include <linux/capability.h>
#include <linux/nsfs.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace detail {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kMesaSeedInSandbox = "/run/shadelab-mesa-seed";

bool under(const fs::path& path, const fs::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p)
    if (p == path.end() || *p != *f) return false;
  return true;
}

// The bwrap command line: only the system (jail.h's systemView: /usr and
// its links, the loader's cache, fresh /dev, /proc, /tmp, /var/tmp and
// /dev/shm) and, read-only at their own paths, the module under test (for
// fault localisation also the reference module that lends it functions: its
// renders give the grader a pass or fail, never an image or a message), the
// folders on LD_LIBRARY_PATH and the shader cache. The repository, the build,
// --out, other submissions, home folders and /run's sockets simply do not
// exist in there. No network; its own pid, ipc and uts namespaces.
std::vector<std::string> bwrapCommand(const fs::path& bwrap, const WorkerOptions& options, const fs::path& mesa_seed) {
  std::vector<std::string> argv = {bwrap.string()};
  const auto view = systemView();
  argv.insert(argv.end(), view.begin(), view.end());
  argv.insert(argv.end(), {"--unshare-net", "--unshare-pid", "--unshare-ipc", "--unshare-uts",
                           "--die-with-parent", "--new-session", "--clearenv", "--chdir", "/"});
  // As root, no user namespace: the engine stays root to give each scene its
  // own unprivileged user, which RLIMIT_NPROC then binds (it never binds real root).
  if (geteuid() != 0) argv.push_back("--unshare-user");

  // Bound back at its own path; the folders bwrap would create for it (mode
  // 0700) are made first, readable, for the scenes' users. What the system
  // view shows already (a library under /usr) needs no binding.
  std::vector<fs::path> made;
  auto bind = [&](const fs::path& path) {
    std::error_code e;
    const fs::path absolute = fs::absolute(path, e).lexically_normal();
    const fs::path real = fs::canonical(absolute, e);
    if (e || under(absolute, "/usr") || under(real, "/usr")) return;
    fs::path folder = "/";
    for (auto part = std::next(absolute.begin()); part != absolute.end() && std::next(part) != absolute.end(); ++part) {
      folder /= *part;
      if (std::find(made.begin(), made.end(), folder) != made.end()) continue;
      made.push_back(folder);
      argv.insert(argv.end(), {"--perms", "0755", "--dir", folder.string()});
    }
    argv.insert(argv.end(), {"--ro-bind", real.string(), absolute.string()});
  };
  if (!options.module.empty()) bind(options.module);
  if (!options.donor.empty()) bind(options.donor);
  if (const char* paths = std::getenv("LD_LIBRARY_PATH")) {  // a locally built Mesa, say
    std::stringstream dirs(paths);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty()) bind(dir);
  }
  if (!mesa_seed.empty()) argv.insert(argv.end(), {"--ro-bind", mesa_seed.string(), kMesaSeedInSandbox});
  // A placeholder that holds the namespaces: says "ready" once bwrap has set
  // everything up, then waits for its stdin to close.
  argv.insert(argv.end(), {"--info-fd", "4", "--", "/bin/sh", "-c", "echo ready; exec cat"});
  return argv;
}

// Reads `fd` until `want` is found, end of file, or the deadline.
bool readUntil(int fd, std::string& into, const std::string& want, Clock::time_point deadline) {
  char buffer[4096];
  while (into.find(want) == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    into.append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

std::string lastLines(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (text.size() > 600) text = "..." + text.substr(text.size() - 600);
  return text;
}

// A running bwrap and the pid (in our namespace) of the process that holds its namespaces.
class BwrapSandbox {
 public:
  BwrapSandbox(const WorkerOptions& options, const fs::path& mesa_seed) {
    const fs::path bwrap = bwrapPath();
    if (bwrap.empty()) throw std::runtime_error("no bwrap on PATH (Debian/Ubuntu: apt-get install bubblewrap)");
    const auto argv = bwrapCommand(bwrap, options, mesa_seed);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    int in[2], out[2], err[2], info[2];
    if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0 ||
        pipe2(info, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid_ == 0) {
      // Out of the way first, so that no dup2 below overwrites a source.
      const int fds[4] = {fcntl(in[0], F_DUPFD, 10), fcntl(out[1], F_DUPFD, 10), fcntl(err[1], F_DUPFD, 10),
                          fcntl(info[1], F_DUPFD, 10)};
      dup2(fds[0], 0);
      dup2(fds[1], 1);
      dup2(fds[2], 2);
      dup2(fds[3], 4);
      close_range(5, ~0U, 0);
      close(3);
      execv(args[0], args.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    close(err[1]);
    close(info[1]);
    stdin_ = in[1];
    stderr_ = err[0];
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    std::string info_text, ready;
    const bool have_info = readUntil(info[0], info_text, "}", deadline);
    const bool is_ready = have_info && readUntil(out[0], ready, "ready", deadline);
    close(info[0]);
    close(out[0]);
    const auto at = info_text.find("\"child-pid\":");
    if (is_ready && at != std::string::npos) holder_ = static_cast<pid_t>(std::atoi(info_text.c_str() + at + 12));
    if (holder_ <= 0) {
      std::string errors;
      readUntil(stderr_, errors, "\n\n<never>", Clock::now() + std::chrono::milliseconds(200));
      stop();
      throw std::runtime_error(bwrap.string() + " did not start: " +
                               (errors.empty() ? std::string("no answer") : lastLines(errors)));
    }
  }
  ~BwrapSandbox() { stop(); }
  BwrapSandbox(const BwrapSandbox&) = delete;
  BwrapSandbox& operator=(const BwrapSandbox&) = delete;

  pid_t holder() const { return holder_; }
  int stdinFd() const { return stdin_; }
  int stderrFd() const { return stderr_; }

  // Closing the placeholder's stdin ends it; the pid namespace goes with it
  // (every process still in there is killed).
  void stop() {
    if (pid_ <= 0) return;
    if (stdin_ >= 0) close(stdin_);
    stdin_ = -1;
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (stderr_ >= 0) close(stderr_);
    stderr_ = -1;
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1, holder_ = -1;
  int stdin_ = -1, stderr_ = -1;
};

// In a forked child: enter the sandbox's namespaces. Without root, that
// starts with the user namespace that owns them (bwrap runs its own processes
// in a nested one), which gives this process every capability in there; they
// are dropped before anything else runs, so nothing in here can unmount what
// hides the repository.
void joinSandbox(pid_t holder) {
  const std::string dir = "/proc/" + std::to_string(holder) + "/ns/";
  struct Ns { const char* name; int flag; int fd; };
  std::vector<Ns> spaces = {{"user", CLONE_NEWUSER, -1}, {"mnt", CLONE_NEWNS, -1},  {"net", CLONE_NEWNET, -1},
                            {"ipc", CLONE_NEWIPC, -1},   {"uts", CLONE_NEWUTS, -1}, {"pid", CLONE_NEWPID, -1}};
  for (auto& ns : spaces) {  // all opened first: after the mount namespace, /proc is the sandbox's
    if (ns.flag == CLONE_NEWUSER) continue;
    ns.fd = open((dir + ns.name).c_str(), O_RDONLY | O_CLOEXEC);
    if (ns.fd < 0) throw std::runtime_error(std::string("cannot open the sandbox's ") + ns.name + " namespace: " + std::strerror(errno));
  }
  struct stat mine{}, owner{};
  const int owner_fd = ioctl(spaces[1].fd, NS_GET_USERNS);
  if (owner_fd < 0 || fstat(owner_fd, &owner) != 0 || stat("/proc/self/ns/user", &mine) != 0)
    throw std::runtime_error(std::string("cannot find the sandbox's user namespace: ") + std::strerror(errno));
  const bool join_user = owner.st_ino != mine.st_ino || owner.st_dev != mine.st_dev;
  if (join_user) spaces[0].fd = owner_fd;
  else close(owner_fd);
  for (auto& ns : spaces) {
    if (ns.fd < 0) continue;
    if (setns(ns.fd, ns.flag) != 0)
      throw std::runtime_error(std::string("cannot join the sandbox's ") + ns.name + " namespace: " + std::strerror(errno));
    close(ns.fd);
  }
  if (join_user) {
    for (int cap = 0; cap <= 63; ++cap) prctl(PR_CAPBSET_DROP, cap, 0, 0, 0);
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2] = {};
    if (syscall(SYS_capset, &header, data) != 0)
      throw std::runtime_error(std::string("cannot drop the sandbox's capabilities: ") + std::strerror(errno));
  }
  prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
}

struct Collected {
  int status = -1;
  bool timed_out = false;
  std::string results;
};

// Reads the pipe to its end (killing `pid` at the deadline), then waits for it.
Collected collect(pid_t pid, int fd, Clock::time_point deadline) {
  Collected c;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      c.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000))) <= 0) continue;
    const ssize_t n = read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    c.results.append(buffer.data(), static_cast<std::size_t>(n));
  }
  waitpid(pid, &c.status, 0);
  return c;
}

// Forks the engine into the sandbox; returns its pid, or -1 with `why`.
pid_t startInside(const BwrapSandbox& sandbox, int results_fd, const std::function<int()>& inside) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  close(sandbox.stdinFd());  // the placeholder must see its stdin close when the grader is done
  try {
    joinSandbox(sandbox.holder());
    // setns(pid) places our children, not us, in the sandbox's pid namespace.
    const pid_t engine = fork();
    if (engine == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      _exit(inside());
    }
    int status = 0;
    if (engine < 0 || waitpid(engine, &status, 0) != engine) _exit(5);
    _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 6);
  } catch (const std::exception& e) {
    const std::string text = std::string(e.what()) + "\n";
    [[maybe_unused]] const auto n = write(2, text.data(), text.size());
    (void)results_fd;
    _exit(7);
  }
}

}  // namespace

bool bwrapWorks(std::string& why) {
  try {
    WorkerOptions options;
    BwrapSandbox sandbox(options, {});
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::strerror(errno));
    const pid_t pid = startInside(sandbox, fds[1], [] {
      // Inside: the repository's files must be gone and writes refused.
      return access("/proc/self/ns/net", R_OK) == 0 ? 0 : 8;
    });
    close(fds[1]);
    const Collected c = collect(pid, fds[0], Clock::now() + std::chrono::seconds(20));
    close(fds[0]);
    if (WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0) return true;
    std::string errors;
    readUntil(sandbox.stderrFd(), errors, "\n\n<never>", Clock::now() + std::chrono::milliseconds(100));
    why = "cannot join its namespaces (status " + std::to_string(c.status) + ")" +
          (errors.empty() ? "" : ": " + lastLines(errors));
    return false;
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
}

std::vector<WorkerResult> renderInSandbox(const std::vector<const Scene*>& scenes, const WorkerOptions& options) {
  const fs::path seed = options.trusted ? fs::path() : mesaShaderCache();
  std::string why;
  Collected c;
  try {
    BwrapSandbox sandbox(options, seed);
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    const int results_fd = fds[1];
    const std::uint32_t uid_base = geteuid() == 0 ? uidBaseFor(getpid()) : 0;  // root: one user per slot
    const pid_t pid = startInside(sandbox, results_fd, [&]() -> int {
      try {
        ForkOptions fork_options;
        fork_options.uid_base = uid_base;
        if (!seed.empty()) fork_options.mesa_cache_seed = kMesaSeedInSandbox;
        const std::string blob = encodeResults(renderForked(scenes, options, fork_options));
        for (std::size_t at = 0; at < blob.size();) {
          const ssize_t n = write(results_fd, blob.data() + at, blob.size() - at);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) return 9;
          at += static_cast<std::size_t>(n);
        }
        return 0;
      } catch (const std::exception& e) {
        std::cerr << "the sandboxed engine failed: " << e.what() << "\n";
        return 10;
      }
    });
    close(fds[1]);
    // The engine stops each scene itself; this only catches one that hangs.
    const double rounds = std::ceil(static_cast<double>(scenes.size()) / std::max(1, options.jobs)) + 1;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(rounds * (options.timeout_seconds + 5) + 30));
    c = collect(pid, fds[0], deadline);
    close(fds[0]);
    if (c.timed_out) why = "the sandboxed engine stopped answering and was killed";
    else if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0)
      why = "the sandboxed engine ended with " +
            (WIFSIGNALED(c.status) ? std::string("signal ") + std::to_string(WTERMSIG(c.status))
                                   : "exit status " + std::to_string(WEXITSTATUS(c.status)));
    if (why.empty()) return decodeResults(c.results, scenes.size());
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::vector<WorkerResult> failed(scenes.size());
  for (auto& r : failed) {
    r.outcome = Outcome::FrameworkError;
    r.message = "the sandbox failed: " + why;
  }
  return failed;
}

}  // namespace detail

}  // namespace shadelab::grader

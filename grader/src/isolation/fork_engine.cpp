// The render engines: one child per job slot, with rlimits, a wall-clock
// timeout per scene, its output captured in a capped file and, as root, a user
// of its own, renders scene after scene (a fresh module and GL context each);
// the parent turns how each scene ended into an Outcome, and starts a fresh
// engine after a scene that crashed, hung or failed. Runs as is for rlimits-only isolation and inside the bubblewrap
// sandbox (sandbox.cpp) for bwrap; docs/isolation.md has the model.
#include "isolation/fork_engine.h"

#include "isolation/jail.h"
#include "isolation/result_codec.h"

#include "shadelab/gl_context.h"
#include "shadelab/grader/render_caught.h"

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <ucontext.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cfenv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <optional>
#include <thread>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

bool writeAll(int fd, const std::string& bytes) {
  for (std::size_t at = 0; at < bytes.size();) {
    const ssize_t n = write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return {};
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

// The processes whose parent is `parent`, from /proc/PID/stat.
std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> children;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    char state = 0;
    int ppid = 0;
    if (close != std::string::npos && std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent)
      children.push_back(std::stoi(name));
  }
  return children;
}

// ---- the engine: a submission's scenes, one after another ------------------

int g_result_fd = -1;  // where the child writes its answer (also from the atexit hook)

void writeResult(const WorkerResult& r) {
  std::string bytes;
  detail::encodeResult(bytes, r);
  writeAll(g_result_fd, bytes);
}

// Student code that calls exit() would otherwise run the process's exit
// handlers, which can hang inside Mesa; this hook runs first and leaves at once.
void onEarlyExit() {
  WorkerResult r;
  r.outcome = Outcome::StudentError;
  r.message = "the student's code called exit() while rendering";
  writeResult(r);
  _exit(3);
}

constexpr char kStackOverflowNote[] = "\n[shadelab: stack overflow]\n";

// A fault within 64 KiB of the stack pointer is a stack overflow: say so in the
// log (the parent looks for the note), then die from the signal as before.
// Runs on an alternate stack in the main thread; other threads die without a note.
void onFault(int sig, siginfo_t* info, void* context) {
  if (info->si_code > 0 && context != nullptr) {  // raised by the kernel, not by kill() or raise()
    const auto* uc = static_cast<const ucontext_t*>(context);
#if defined(__x86_64__)
    const auto sp = static_cast<std::uintptr_t>(uc->uc_mcontext.gregs[REG_RSP]);
#elif defined(__aarch64__)
    const auto sp = static_cast<std::uintptr_t>(uc->uc_mcontext.sp);
#else
    const std::uintptr_t sp = 0;
#endif
    const auto addr = reinterpret_cast<std::uintptr_t>(info->si_addr);
    if (sp != 0 && addr + 65536 >= sp && addr <= sp + 65536) {
      [[maybe_unused]] const auto n = write(2, kStackOverflowNote, sizeof kStackOverflowNote - 1);
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

void noteStackOverflows() {
  static char alternate[64 * 1024];
  stack_t ss{};
  ss.ss_sp = alternate;
  ss.ss_size = sizeof alternate;
  sigaltstack(&ss, nullptr);
  struct sigaction action {};
  action.sa_sigaction = onFault;
  action.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  sigaction(SIGSEGV, &action, nullptr);
  sigaction(SIGBUS, &action, nullptr);
}

struct EngineSetup {
  fs::path result_file, log_file, mesa_cache;
  pid_t parent = 0;
  std::uint32_t uid = 0;  // 0 = keep the grader's user
  rlim_t cpu_seconds = 0;  // per scene
  rlim_t address_space = 0, file_size = 0, processes = 0;
  int command_fd = -1, done_fd = -1;  // the pipes' engine ends: scene numbers in, scene numbers out
};

void limit(int resource, rlim_t soft, rlim_t hard) {
  rlimit current{};
  getrlimit(resource, &current);
  rlimit wanted{std::min(soft, current.rlim_max), std::min(hard, current.rlim_max)};
  setrlimit(resource, &wanted);
}

// Engine file descriptors, fixed so that the loop needs no state.
constexpr int kResultFd = 3, kCommandFd = 4, kDoneFd = 5;
// Set in a finished scene's number when the engine exits after it.
constexpr std::uint64_t kRetiring = std::uint64_t(1) << 63;

bool readIndex(int fd, std::uint64_t& index) {
  std::size_t at = 0;
  auto* bytes = reinterpret_cast<char*>(&index);
  while (at < sizeof index) {
    const ssize_t n = read(fd, bytes + at, sizeof index - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

bool writeIndex(int fd, std::uint64_t index) {
  return writeAll(fd, std::string(reinterpret_cast<const char*>(&index), sizeof index));
}

// A scene's module is a fresh copy of the student's, loaded from memory: its
// statics start as the compiler wrote them, whatever the scenes before it did
// (a counter, a cache, a flag), so no scene's result depends on the order.
std::unique_ptr<Implementation> freshModule(const fs::path& module, const std::string& bytes, bool first) {
  if (first) return Implementation::load(module);  // its errors name the real file
  // Named as the module, so that /proc/PID/maps still says whose code it is.
  const int fd = memfd_create(module.filename().c_str(), 0);
  if (fd < 0 || !writeAll(fd, bytes)) throw std::runtime_error(std::string("cannot copy the module: ") + std::strerror(errno));
  auto impl = Implementation::load("/proc/self/fd/" + std::to_string(fd));
  close(fd);  // the mapping keeps it
  return impl;
}

// Kills what the previous scene left running: as a slot's own user, kill(-1)
// reaches that user's processes and never the engine itself; otherwise its
// children (their orphans come to the parent, a subreaper, which kills them).
void killLeftovers(bool own_user) {
  if (own_user) {
    kill(-1, SIGKILL);
    while (waitpid(-1, nullptr, 0) > 0) {  // its own children, reaped: no zombie answers kill(pid, 0)
    }
    return;
  }
  for (const pid_t pid : childrenOf(getpid())) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}

// Address space in use, from /proc/self/statm (pages).
std::uint64_t addressSpaceInUse() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

// One scene, in the engine: a fresh module and (renderScene) a fresh GL context.
WorkerResult renderOne(const Scene& scene, const std::vector<std::string>& substituted, const WorkerOptions& options,
                       const EngineSetup& setup, const std::string& module_bytes, bool first) {
  WorkerResult r;
  try {
    auto impl = freshModule(options.module, module_bytes, first);
    if (!substituted.empty()) impl->substitute(Implementation::load(options.donor), substituted);
    impl->recordCalls();
    CaughtRender caught = renderCaught(scene, *impl, setup.address_space);
    r.outcome = caught.outcome;
    r.message = std::move(caught.message);
    r.render = std::move(caught.render);
  } catch (const std::bad_alloc&) {
    r.outcome = Outcome::OutOfMemory;
    r.message = "ran out of memory while loading the implementation (std::bad_alloc)";
  } catch (const std::exception& e) {
    r.outcome = Outcome::FrameworkError;
    r.message = e.what();
  }
  r.called = Implementation::takeCalls();
  return r;
}

// The engine: renders the scenes the parent names, one at a time, until the
// command pipe closes. Runs in the child: never returns.
[[noreturn]] void engineMain(const std::vector<const Scene*>& scenes, const WorkerOptions& options,
                             const EngineSetup& setup) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != setup.parent) _exit(1);

  // Files first (as the grader's user, in a folder only it can list), then
  // the limits, then the unprivileged user, then student code.
  const int result_fd = open(setup.result_file.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  const int log_fd = open(setup.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0600);
  const int null_fd = open("/dev/null", O_RDONLY);
  if (result_fd < 0 || log_fd < 0 || null_fd < 0) _exit(4);
  // The pipes above 5 first, so that the dup2s below cannot overwrite them.
  const int command_fd = fcntl(setup.command_fd, F_DUPFD_CLOEXEC, 16);
  const int done_fd = fcntl(setup.done_fd, F_DUPFD_CLOEXEC, 16);
  if (command_fd < 0 || done_fd < 0) _exit(4);
  dup2(null_fd, 0);
  dup2(log_fd, 1);  // "print gigabytes" ends at the file-size limit
  dup2(log_fd, 2);
  dup2(result_fd, kResultFd);
  dup2(command_fd, kCommandFd);
  dup2(done_fd, kDoneFd);
  close_range(kDoneFd + 1, ~0U, 0);  // the sandbox's pipe to the trusted parent, and anything else
  g_result_fd = kResultFd;
  if (!options.trusted) detail::scrubEnvironment();  // none of the grader's variables reach student code
  if (!setup.mesa_cache.empty()) setenv("MESA_SHADER_CACHE_DIR", setup.mesa_cache.c_str(), 1);

  // RLIMIT_CPU counts the engine's whole life: its hard limit covers every
  // scene, and the soft limit is moved to "used + one scene's" before each.
  const rlim_t cpu_hard = setup.cpu_seconds * static_cast<rlim_t>(scenes.size() + 1) + 1;
  limit(RLIMIT_CORE, 0, 0);
  limit(RLIMIT_CPU, setup.cpu_seconds, cpu_hard);
  limit(RLIMIT_AS, setup.address_space, setup.address_space);
  limit(RLIMIT_FSIZE, setup.file_size, setup.file_size);
  limit(RLIMIT_NPROC, setup.processes, setup.processes);
  signal(SIGXFSZ, SIG_IGN);  // past the limit, writes fail with EFBIG instead of killing the scene
  signal(SIGPIPE, SIG_DFL);  // the parent ignores it; student code gets the usual default
  noteStackOverflows();

  if (setup.uid != 0) {
    const gid_t gid = setup.uid;
    if (setgroups(0, nullptr) != 0 || setresgid(gid, gid, gid) != 0 || setresuid(setup.uid, setup.uid, setup.uid) != 0) {
      WorkerResult r;
      r.message = std::string("cannot switch to the unprivileged user ") + std::to_string(setup.uid) + ": " +
                  std::strerror(errno);
      writeResult(r);
      _exit(5);
    }
  }

  try {
    warmUpRenderer();  // before any student code: the first scene's time is then like any other's
  } catch (const std::exception&) {
    // No GL here: the first scene says so, with the backend's own words.
  }
  const std::string module_bytes = readFile(options.module);
  fenv_t clean_fenv;
  fegetenv(&clean_fenv);
  std::atexit(onEarlyExit);
  std::uint64_t index = 0;
  for (bool first = true; readIndex(kCommandFd, index) && index < scenes.size(); first = false) {
    if (!first) killLeftovers(setup.uid != 0);
    // The scene's output and result start empty (the log is O_APPEND, so it
    // writes from 0 again; the file-size limit counts from 0 again).
    if (ftruncate(1, 0) != 0 || ftruncate(kResultFd, 0) != 0 || lseek(kResultFd, 0, SEEK_SET) != 0) _exit(4);
    rusage used{};
    getrusage(RUSAGE_SELF, &used);
    limit(RLIMIT_CPU, static_cast<rlim_t>(used.ru_utime.tv_sec + used.ru_stime.tv_sec) + setup.cpu_seconds + 1, cpu_hard);
    fesetenv(&clean_fenv);  // a rounding mode or flush-to-zero set by the previous scene's code
    static const std::vector<std::string> kNone;
    const auto& substituted = index < options.substitutions.size() ? options.substitutions[index] : kNone;
    const WorkerResult r = renderOne(*scenes[index], substituted, options, setup, module_bytes, first);
    writeResult(r);
    std::fflush(nullptr);
    // An engine that grew past half its address space starts afresh, so that
    // what one scene leaked cannot run a later one out of memory.
    const bool retire = addressSpaceInUse() > setup.address_space / 2;
    if (!writeIndex(kDoneFd, retire ? index | kRetiring : index) || retire) break;
  }
  _exit(0);  // skip static destructors: they belong to the parent
}

// ---- the parent ----------------------------------------------------------

std::string signalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* text = sigdescr_np(sig);
  std::string description = text != nullptr ? text : "unknown signal";
  if (!description.empty()) description[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(description[0])));
  return (abbrev != nullptr ? std::string("SIG") + abbrev : "signal " + std::to_string(sig)) + " (" + description + ")";
}

// The last lines the child printed, for the message: printable, short.
std::string outputTail(const fs::path& log, bool& stack_overflow, bool& out_of_memory) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const auto size = static_cast<std::streamoff>(in.tellg());
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string text(static_cast<std::size_t>(size - from), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  for (auto at = text.find(kStackOverflowNote); at != std::string::npos; at = text.find(kStackOverflowNote)) {
    stack_overflow = true;
    text.erase(at, sizeof kStackOverflowNote - 1);
  }
  out_of_memory = text.find("out of memory") != std::string::npos || text.find("Allocation failed") != std::string::npos;
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (text.size() > 400) text = "..." + text.substr(text.size() - 400);
  for (char& c : text)
    if (c == '\n') c = '|';
    else if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return text;
}

// Every process of one slot's user: only that user can be signalled by a
// helper running as it, so kill(-1) reaches exactly the scene's leftovers.
// Orphans of a finished scene are re-parented to us (a subreaper): kill and
// reap every child that is not a running scene. Only these pids are waited
// for: a running scene's exit status must stay for the main loop.
template <typename Running>
void killOrphans(const Running& running) {
  for (int round = 0; round < 50; ++round) {
    std::vector<pid_t> found;
    for (const pid_t pid : childrenOf(getpid()))
      if (running.count(pid) == 0) found.push_back(pid);
    if (found.empty()) return;
    for (const pid_t pid : found) kill(pid, SIGKILL);
    for (const pid_t pid : found) waitpid(pid, nullptr, 0);
  }
}

std::uintmax_t folderSize(const fs::path& folder) {
  std::uintmax_t size = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec)) size += it->file_size(ec);
  return size;
}

// A private, writable copy of the shader cache for one slot: Mesa turns its
// cache off when it cannot write it (every shader compiled again, +60% CPU),
// and a cache shared with student code would let one submission plant
// compiled code for the next.
fs::path prepareShaderCache(const fs::path& dir, int slot, std::uint32_t uid, const fs::path& seed) {
  const fs::path home = dir / ("mesa-" + std::to_string(slot));
  std::error_code ec;
  fs::create_directories(home / "mesa_shader_cache", ec);
  if (!seed.empty() && fs::is_directory(seed, ec) && folderSize(seed) < (64u << 20))
    fs::copy(seed, home / "mesa_shader_cache", fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (uid != 0) {
    for (auto it = fs::recursive_directory_iterator(home, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (lchown(it->path().c_str(), uid, uid) != 0) break;
    if (chown(home.c_str(), uid, uid) != 0) return {};
    chmod(home.c_str(), 0700);
  }
  return home;
}

}  // namespace

namespace detail {

std::uint32_t uidBaseFor(pid_t owner) {
  // 2^31 + pid * 256: above every ordinary user, one block of 256 per grader.
  return (1u << 31) + static_cast<std::uint32_t>(owner) * 256u;
}

fs::path mesaShaderCache() {
  auto flag = [](const char* name) { const char* v = std::getenv(name); return v != nullptr && *v != '\0' ? v : nullptr; };
  if (const char* off = flag("MESA_SHADER_CACHE_DISABLE"); off != nullptr && std::strcmp(off, "false") != 0) return {};
  fs::path base;
  if (const char* dir = flag("MESA_SHADER_CACHE_DIR")) base = dir;
  else if (const char* xdg = flag("XDG_CACHE_HOME")) base = xdg;
  else if (const char* home = flag("HOME")) base = fs::path(home) / ".cache";
  std::error_code ec;
  const fs::path cache = base / "mesa_shader_cache";
  return !base.empty() && fs::is_directory(cache, ec) ? cache : fs::path();
}

std::vector<WorkerResult> renderForked(const std::vector<const Scene*>& scenes, const WorkerOptions& options,
                                       const ForkOptions& fork_options) {
  using Clock = std::chrono::steady_clock;
  std::vector<WorkerResult> results(scenes.size());
  char dir_template[] = "/tmp/shadelab-workers-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) throw std::runtime_error("cannot create a temporary folder in /tmp");
  const fs::path dir = dir_template;
  const bool drop_user = fork_options.uid_base != 0 && !options.trusted;
  if (drop_user) chmod(dir.c_str(), 0711);  // the slots' users reach their own cache folder, list nothing

  // The slots' users load the module from here: its own folder may not be
  // theirs to read (a checkout under a 0700 folder, such as mktemp -d's).
  WorkerOptions child_options = options;
  const auto readableCopy = [&](fs::path& module, const char* name) {
    if (!drop_user || module.empty()) return;
    fs::copy_file(module, dir / name);
    module = dir / name;
    fs::permissions(module, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  };
  readableCopy(child_options.module, "module.so");
  readableCopy(child_options.donor, "donor.so");

  const int slots = std::clamp(options.jobs, 1, 256);
  const rlim_t cpus = std::max(1u, std::thread::hardware_concurrency());
  const rlim_t tasks_per_scene = 64 + 4 * cpus;  // llvmpipe's and the phong pipeline's threads, and headroom
  EngineSetup base;
  base.parent = getpid();
  base.cpu_seconds = static_cast<rlim_t>(std::ceil(options.timeout_seconds * static_cast<double>(cpus))) + 1;
  base.address_space = options.address_space_bytes != 0 ? options.address_space_bytes : defaultAddressSpaceLimit();
  base.processes = drop_user ? tasks_per_scene : tasksOfUser(getuid()) + tasks_per_scene * static_cast<rlim_t>(slots);
  base.file_size = 64u << 20;
  for (const Scene* scene : scenes)
    base.file_size = std::max<rlim_t>(base.file_size, rlim_t(scene->width) * scene->height * 32 + (1u << 20));

  // One engine per slot, started when a slot has work and none is running.
  struct Engine {
    pid_t pid = -1;
    int command_fd = -1, done_fd = -1;  // the parent's ends
    std::optional<std::size_t> scene;   // what it renders now
    Clock::time_point deadline;
  };
  std::vector<Engine> engines(static_cast<std::size_t>(slots));
  std::vector<std::optional<fs::path>> caches(static_cast<std::size_t>(slots));
  std::size_t next = 0;
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_seconds));
  auto slotUser = [&](int slot) { return drop_user ? fork_options.uid_base + static_cast<std::uint32_t>(slot) : 0u; };
  auto fileOf = [&](int slot, const char* kind) { return dir / ("slot" + std::to_string(slot) + kind); };
  auto runningPids = [&] {
    std::map<pid_t, int> pids;
    for (int s = 0; s < slots; ++s)
      if (engines[static_cast<std::size_t>(s)].pid > 0) pids[engines[static_cast<std::size_t>(s)].pid] = s;
    return pids;
  };

  prctl(PR_SET_CHILD_SUBREAPER, 1);  // a scene's orphans come to us, not to init
  // A pipe to an engine that died gives EPIPE, not a signal that kills the grader.
  const auto previous_sigpipe = signal(SIGPIPE, SIG_IGN);
  // Map libOSMesa once here (a dlopen only: no context, no threads yet), so
  // that each engine does not pay ~60 ms to load it again. EGL's loader also
  // opens a display, which must not be shared across fork().
  if (requestedGlBackend() == GlBackend::OSMesa) preloadGlLibrary(GlBackend::OSMesa);
  std::fflush(nullptr);  // nothing buffered may be written twice by a child

  auto start = [&](int slot) {
    Engine& e = engines[static_cast<std::size_t>(slot)];
    EngineSetup setup = base;
    setup.uid = slotUser(slot);
    setup.result_file = fileOf(slot, ".result");
    setup.log_file = fileOf(slot, ".log");
    if (!options.trusted) {
      auto& cache = caches[static_cast<std::size_t>(slot)];
      if (!cache) cache = prepareShaderCache(dir, slot, setup.uid, fork_options.mesa_cache_seed);
      setup.mesa_cache = *cache;
    }
    int command[2], done[2];
    if (pipe2(command, O_CLOEXEC) != 0 || pipe2(done, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
    setup.command_fd = command[0];
    setup.done_fd = done[1];
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) engineMain(scenes, child_options, setup);
    close(command[0]);
    close(done[1]);
    setpgid(pid, pid);
    e.pid = pid;
    e.command_fd = command[1];
    e.done_fd = done[0];
  };
  // Ends an engine (`reaped`: it has been waited for already): its process
  // group, its user's processes, its pipes, the orphans it left.
  auto stop = [&](int slot, bool reaped = false) {
    Engine& e = engines[static_cast<std::size_t>(slot)];
    kill(-e.pid, SIGKILL);
    if (!reaped) {
      kill(e.pid, SIGKILL);
      waitpid(e.pid, nullptr, 0);
    }
    close(e.command_fd);
    close(e.done_fd);
    if (drop_user) killUserProcesses(slotUser(slot));
    e = Engine{};
    if (!options.trusted) killOrphans(runningPids());
  };
  // What one scene's engine left: its result, or how it died.
  auto finish = [&](int slot, std::size_t i, std::optional<int> death) {
    WorkerResult& r = results[i];
    const std::string blob = readFile(fileOf(slot, ".result"));
    bool stack_overflow = false, out_of_memory = false;
    const std::string output = outputTail(fileOf(slot, ".log"), stack_overflow, out_of_memory);
    std::error_code ec;
    const auto printed = fs::file_size(fileOf(slot, ".log"), ec);
    const int status = death.value_or(0);
    if (death && WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      if (r.outcome == Outcome::TimedOut) {
        // stopped by us
      } else if (sig == SIGXCPU) {
        r.outcome = Outcome::TimedOut;
        r.message = "rendering used more than its " + std::to_string(base.cpu_seconds) +
                    " s of CPU time and was stopped (an endless loop?)";
      } else if (sig == SIGABRT && out_of_memory) {
        r.outcome = Outcome::OutOfMemory;
        r.message = "ran out of memory at the " + std::to_string(base.address_space >> 30) +
                    " GiB address-space limit (the renderer aborted)";
      } else {
        r.outcome = Outcome::Crashed;
        r.message = "the renderer crashed with " + signalName(sig) + " while running the implementation's code";
        if (stack_overflow) r.message += ": a stack overflow (endless recursion, or a huge local array?)";
      }
    } else if (!blob.empty()) {  // a clean answer, or exit code 3 = early exit, recorded
      try {
        r = detail::decodeResult(blob);
      } catch (const std::exception& e) {
        r.outcome = Outcome::StudentError;
        r.message = std::string("the worker's result is unreadable (") + e.what() + "); did student code exit early?";
      }
    } else {
      r.outcome = Outcome::StudentError;
      r.message = "the renderer exited with status " + std::to_string(WEXITSTATUS(status)) +
                  " before finishing: does the student code call exit()?";
    }
    const bool clean = r.outcome == Outcome::Rendered || r.outcome == Outcome::NotImplemented;
    if (!clean) {
      if (!ec && printed >= base.file_size) r.message += "; its output was cut at " + std::to_string(printed >> 20) + " MiB";
      if (!output.empty()) r.message += "; its last output: \"" + output + "\"";
    }
    return clean;
  };

  std::vector<pollfd> polled;
  while (true) {
    // Work for every idle slot.
    for (int slot = 0; slot < slots && next < scenes.size(); ++slot) {
      Engine& e = engines[static_cast<std::size_t>(slot)];
      if (e.scene) continue;
      if (e.pid < 0) start(slot);
      // Empty before the engine starts the scene: a result or log left from
      // its previous scene can never be read as this one's.
      std::error_code ec;
      fs::resize_file(fileOf(slot, ".result"), 0, ec);
      fs::resize_file(fileOf(slot, ".log"), 0, ec);
      if (!writeIndex(e.command_fd, next)) throw std::runtime_error("a render engine's pipe is closed");
      e.scene = next++;
      e.deadline = Clock::now() + limit;
    }
    polled.clear();
    for (const Engine& e : engines)
      if (e.scene) polled.push_back({e.done_fd, POLLIN, 0});
    if (polled.empty()) break;
    poll(polled.data(), polled.size(), 2);

    for (int slot = 0; slot < slots; ++slot) {
      Engine& e = engines[static_cast<std::size_t>(slot)];
      if (!e.scene) continue;
      const std::size_t i = *e.scene;
      pollfd ready{e.done_fd, POLLIN, 0};
      std::uint64_t answered = 0;
      if (poll(&ready, 1, 0) == 1 && (ready.revents & POLLIN) && readIndex(e.done_fd, answered) &&
          (answered & ~kRetiring) == i) {
        e.scene.reset();
        // A scene that failed badly, or an engine that retires: the next scene gets a fresh one.
        if (!finish(slot, i, std::nullopt) || (answered & kRetiring) != 0) stop(slot);
        else if (!options.trusted) killOrphans(runningPids());
        continue;
      }
      int status = 0;
      if (waitpid(e.pid, &status, WNOHANG) == e.pid) {  // died during its scene
        stop(slot, /*reaped=*/true);
        finish(slot, i, status);
        continue;
      }
      if (Clock::now() > e.deadline && results[i].outcome != Outcome::TimedOut) {
        kill(-e.pid, SIGKILL);
        kill(e.pid, SIGKILL);
        results[i].outcome = Outcome::TimedOut;
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", options.timeout_seconds);
        results[i].message =
            std::string("rendering took longer than ") + seconds + " s and was stopped (an endless loop?)";
      }
    }
  }
  for (int slot = 0; slot < slots; ++slot)
    if (engines[static_cast<std::size_t>(slot)].pid > 0) stop(slot);
  killOrphans(std::map<pid_t, int>{});
  prctl(PR_SET_CHILD_SUBREAPER, 0);
  signal(SIGPIPE, previous_sigpipe);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return results;
}

}  // namespace detail

}  // namespace shadelab::grader

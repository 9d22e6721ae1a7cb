#include "shadelab/grader/worker.h"

#include "shadelab/gl_context.h"
#include "shadelab/student_error.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>

namespace shadelab::grader {

namespace fs = std::filesystem;

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Rendered: return "rendered";
    case Outcome::NotImplemented: return "not implemented";
    case Outcome::StudentError: return "error";
    case Outcome::FrameworkError: return "framework error";
    case Outcome::Crashed: return "crash";
    case Outcome::TimedOut: return "timeout";
    case Outcome::OutOfMemory: return "out of memory";
  }
  return "?";
}

namespace {

// The worker's answer travels through a file: a length-prefixed binary record.
class Writer {
 public:
  explicit Writer(const fs::path& file) : out_(file, std::ios::binary) {}
  template <typename T> void pod(const T& v) { out_.write(reinterpret_cast<const char*>(&v), sizeof v); }
  void str(const std::string& s) { pod<std::uint64_t>(s.size()); out_.write(s.data(), std::streamsize(s.size())); }
  void floats(const std::vector<float>& v) { pod<std::uint64_t>(v.size()); out_.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(float))); }
  bool ok() { out_.flush(); return bool(out_); }
 private:
  std::ofstream out_;
};

class Reader {
 public:
  explicit Reader(const fs::path& file) : in_(file, std::ios::binary) {}
  template <typename T> T pod() { T v{}; in_.read(reinterpret_cast<char*>(&v), sizeof v); return v; }
  std::string str() { std::string s(checked(pod<std::uint64_t>()), '\0'); in_.read(s.data(), std::streamsize(s.size())); return s; }
  std::vector<float> floats() { std::vector<float> v(checked(pod<std::uint64_t>())); in_.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(float))); return v; }
  bool ok() const { return bool(in_); }
 private:
  std::size_t checked(std::uint64_t n) { if (!in_ || n > (1ull << 32)) throw std::runtime_error("corrupt worker result"); return n; }
  std::ifstream in_;
};

void writeResult(const fs::path& file, const WorkerResult& r) {
  Writer w(file);
  w.pod(static_cast<int>(r.outcome));
  w.str(r.message);
  w.pod(r.render.milliseconds);
  w.str(r.render.gl.backend); w.str(r.render.gl.version); w.str(r.render.gl.renderer); w.str(r.render.gl.vendor);
  w.pod<std::uint64_t>(r.render.gl_errors.size());
  for (const auto& e : r.render.gl_errors) w.str(e);
  w.pod(r.render.numeric);
  w.pod(r.render.image.width); w.pod(r.render.image.height);
  w.floats(r.render.image.pixels);
  w.ok();
}

WorkerResult readResult(const fs::path& file) {
  Reader in(file);
  WorkerResult r;
  r.outcome = static_cast<Outcome>(in.pod<int>());
  r.message = in.str();
  r.render.milliseconds = in.pod<double>();
  r.render.gl.backend = in.str(); r.render.gl.version = in.str(); r.render.gl.renderer = in.str(); r.render.gl.vendor = in.str();
  for (auto n = in.pod<std::uint64_t>(); n > 0 && n < 64; --n) r.render.gl_errors.push_back(in.str());
  r.render.numeric = in.pod<NumericIssues>();
  r.render.image.width = in.pod<int>(); r.render.image.height = in.pod<int>();
  r.render.image.pixels = in.floats();
  if (!in.ok() || r.render.image.pixels.size() != std::size_t(r.render.image.width) * r.render.image.height * 4)
    throw std::runtime_error("truncated worker result");
  return r;
}

// Where the child writes its answer; read by the atexit hook below.
fs::path g_result_file;

// Student code that calls exit() would otherwise run the process's exit
// handlers, which can hang inside Mesa; this hook runs first and leaves at once.
void onEarlyExit() {
  WorkerResult r;
  r.outcome = Outcome::StudentError;
  r.message = "the student's code called exit() while rendering";
  writeResult(g_result_file, r);
  _exit(3);
}

// Runs in the child: never returns.
[[noreturn]] void workerMain(const Scene& scene, const WorkerOptions& options, const fs::path& result_file) {
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  g_result_file = result_file;
  std::atexit(onEarlyExit);
  WorkerResult r;
  try {
    auto impl = Implementation::load(options.module);
    try {
      r.render = renderScene(scene, *impl);
      r.outcome = Outcome::Rendered;
    } catch (const NotImplemented& e) {
      r.outcome = Outcome::NotImplemented;
      r.message = e.function() + " is not implemented (it still throws NotImplemented)";
    } catch (const StudentError& e) {
      r.outcome = Outcome::StudentError;
      r.message = e.what();
    } catch (const GlError& e) {
      r.outcome = Outcome::FrameworkError;
      r.message = e.what();
    } catch (const std::exception& e) {
      r.outcome = Outcome::StudentError;
      r.message = std::string("exception while rendering: ") + e.what();
    } catch (...) {
      r.outcome = Outcome::StudentError;
      r.message = "student code threw something that is not a std::exception";
    }
  } catch (const std::exception& e) {
    r.outcome = Outcome::FrameworkError;
    r.message = e.what();
  }
  writeResult(result_file, r);
  std::fflush(nullptr);
  _exit(0);  // skip static destructors: they belong to the parent
}

std::string signalText(int status) {
  const int sig = WTERMSIG(status);
  return std::string("the renderer crashed with signal ") + std::to_string(sig) + " (" + strsignal(sig) +
         ") while running the implementation's code";
}

}  // namespace

std::vector<WorkerResult> renderInWorkers(const std::vector<const Scene*>& scenes, const WorkerOptions& options) {
  using Clock = std::chrono::steady_clock;
  std::vector<WorkerResult> results(scenes.size());
  char dir_template[] = "/tmp/shadelab-workers-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) throw std::runtime_error("cannot create a temporary folder in /tmp");
  const fs::path dir = dir_template;

  struct Running { std::size_t index; Clock::time_point deadline; };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_seconds));
  // Map libOSMesa once here (a dlopen only: no context, no threads yet), so
  // that each forked worker does not pay ~60 ms to load it again. EGL's
  // loader also opens a display, which must not be shared across fork().
  if (requestedGlBackend() == GlBackend::OSMesa) preloadGlLibrary(GlBackend::OSMesa);
  std::fflush(nullptr);  // nothing buffered may be written twice by a child

  while (next < scenes.size() || !running.empty()) {
    while (next < scenes.size() && static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      const fs::path file = dir / (std::to_string(next) + ".result");
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) workerMain(*scenes[next], options, file);
      running[pid] = {next, Clock::now() + limit};
      ++next;
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0 && running.count(done)) {
      const std::size_t i = running[done].index;
      running.erase(done);
      const fs::path file = dir / (std::to_string(i) + ".result");
      WorkerResult& r = results[i];
      if (WIFSIGNALED(status)) {
        const bool killed_by_us = r.outcome == Outcome::TimedOut;
        if (!killed_by_us) { r.outcome = Outcome::Crashed; r.message = signalText(status); }
      } else if (WIFEXITED(status) && fs::exists(file)) {  // exit code 3 = early exit, recorded
        try { r = readResult(file); } catch (const std::exception& e) {
          r.outcome = Outcome::StudentError;
          r.message = std::string("the worker's result is unreadable (") + e.what() + "); did student code exit early?";
        }
      } else {
        r.outcome = Outcome::StudentError;
        r.message = "the renderer exited with status " + std::to_string(WEXITSTATUS(status)) +
                    " before finishing: does the student code call exit()?";
      }
      continue;
    }
    const auto now = Clock::now();
    for (auto& [pid, run] : running)
      if (now > run.deadline && results[run.index].outcome != Outcome::TimedOut) {
        kill(pid, SIGKILL);
        results[run.index].outcome = Outcome::TimedOut;
        results[run.index].message = "rendering took longer than " + std::to_string(int(options.timeout_seconds)) +
                                     " s and was stopped (an endless loop?)";
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  fs::remove_all(dir);
  return results;
}

}  // namespace shadelab::grader

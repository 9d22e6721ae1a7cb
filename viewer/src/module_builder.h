// Rebuilding the student's module while the viewer runs: a watcher over the
// exercise sources and a builder on a background thread whose output (compiler
// messages included) the window shows.
//
// Two ways to build, chosen by buildSetupFor:
//   cmake  - the root is the source tree the build folder was configured from:
//            `cmake --build BUILD --target shadelab_exercises`, the module in
//            BUILD/modules/, exactly what the grader loads.
//   direct - any other root (a copy of the exercises, a student's checkout): the
//            build's module recipe (shadelab/grader/module_recipe.h, the flags CMake
//            uses), one object per source under a cache folder, then one link.
//
// A source that does not compile costs only its own exercise: the module is
// linked without that exercise's sources, its functions stubbed (they throw
// NotImplemented, framework/module/tables_entry.cpp), and the viewer shows its
// scenes' compile error while every other exercise renders. In cmake mode a
// failed build is redone direct for that.
#pragma once

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace shadelab::viewer {

struct BuildSetup {
  enum class Kind { CMake, Direct };
  Kind kind = Kind::CMake;
  std::filesystem::path root;       // holds exercises/
  std::filesystem::path build_dir;  // the configured build folder (cmake)
  std::filesystem::path module;     // where the built module appears
  std::filesystem::path cache_dir;  // objects and the module (direct, and cmake's per-file fallback)
  std::string compiler;
  std::vector<std::string> flags;
  std::vector<std::filesystem::path> include_dirs;
  std::vector<std::filesystem::path> entry_sources;  // framework/module/*.cpp
  std::string describe() const;
};

// cmake when `root` is the source folder recorded in build_dir/CMakeCache.txt,
// direct otherwise (objects in a folder under the system's temporary folder).
BuildSetup buildSetupFor(const std::filesystem::path& root, const std::filesystem::path& build_dir);

// The student's source files: *.cpp, *.cc, *.h, *.hpp under root/exercises/, sorted.
std::vector<std::filesystem::path> watchedSources(const std::filesystem::path& root);

// Polls the sources' names, sizes and modification times. changed() reports a
// change once, after it has held still for one more poll (an editor's save can
// take more than one write).
class SourceWatcher {
 public:
  explicit SourceWatcher(std::filesystem::path root);
  bool changed();
  // The newest modification time of any watched source.
  std::filesystem::file_time_type newest() const;

 private:
  std::string signature() const;
  std::filesystem::path root_;
  std::string current_, pending_;
};

// An exercise linked as stubs: its source did not compile (or it has none).
struct UncompiledExercise {
  std::string exercise;     // its folder: "02_lighting"
  std::string source;       // relative to exercises/: "02_lighting/lighting.cpp"
  std::string first_error;  // the compiler's first error (grader::firstCompilerError)
  // "02_lighting/lighting.cpp does not compile", or "04_fog has no source".
  std::string describe() const { return source.empty() ? exercise + " has no source" : source + " does not compile"; }
};

struct BuildResult {
  bool ok = false;  // a module was linked; some exercises may be stubs (uncompiled)
  std::string output;  // the build's stdout and stderr
  std::filesystem::path module;
  std::vector<UncompiledExercise> uncompiled;
  double seconds = 0;
  bool complete() const { return ok && uncompiled.empty(); }
  // The exercise's entry when it was linked as stubs, else null.
  const UncompiledExercise* uncompiledExercise(const std::string& exercise) const;
};

class ModuleBuilder {
 public:
  explicit ModuleBuilder(BuildSetup setup);
  ~ModuleBuilder();
  ModuleBuilder(const ModuleBuilder&) = delete;
  ModuleBuilder& operator=(const ModuleBuilder&) = delete;

  // Starts a build on the background thread; during one, queues one more.
  void request();
  bool busy() const;
  // The finished build's result, once.
  std::optional<BuildResult> take();
  // Seconds the running build has taken so far.
  double elapsed() const;

  // Builds on the calling thread.
  BuildResult buildNow() const;
  const BuildSetup& setup() const { return setup_; }

 private:
  void run();
  BuildResult buildWithCMake() const;
  BuildResult buildDirect() const;
  BuildSetup setup_;
  mutable std::mutex mutex_;
  std::thread thread_;
  bool busy_ = false, again_ = false;
  std::chrono::steady_clock::time_point started_;
  std::optional<BuildResult> result_;
};

// Runs a shell command; its exit status and output (stderr folded into stdout).
struct CommandOutput {
  int status = -1;
  std::string output;
};
CommandOutput runCommand(const std::string& command);
std::string shellQuote(const std::string& text);

}  // namespace shadelab::viewer

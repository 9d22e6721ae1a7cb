#include "module_builder.h"

#include "shadelab/grader/module_recipe.h"
#include "shadelab_view_build_config.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

namespace shadelab::viewer {

namespace fs = std::filesystem;

namespace {

std::string cachedSourceDir(const fs::path& build_dir) {
  std::ifstream in(build_dir / "CMakeCache.txt");
  std::string line;
  const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return line.substr(key.size());
  return {};
}

fs::path canonicalOr(const fs::path& p) {
  std::error_code error;
  fs::path c = fs::weakly_canonical(fs::absolute(p), error);
  return error ? p : c;
}

bool isSource(const fs::path& p) {
  const std::string ext = p.extension().string();
  const std::string name = p.filename().string();
  if (name.empty() || name[0] == '.' || name[0] == '#') return false;
  return ext == ".cpp" || ext == ".cc" || ext == ".h" || ext == ".hpp";
}

fs::file_time_type mtime(const fs::path& p) {
  std::error_code error;
  const auto t = fs::last_write_time(p, error);
  return error ? fs::file_time_type::min() : t;
}

}  // namespace

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

CommandOutput runCommand(const std::string& command) {
  CommandOutput result;
  // LC_ALL=C: plain ASCII quotes in the compiler's messages (the window's font has no others).
  // Exported: the command may be a list (cd DIR && compile).
  FILE* pipe = popen(("export LC_ALL=C; { " + command + "; } 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    result.output = "cannot run: " + command;
    return result;
  }
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return result;
}

std::string BuildSetup::describe() const {
  if (kind == Kind::CMake) return "cmake --build " + build_dir.string() + " --target shadelab_exercises";
  return compiler + " (objects in " + cache_dir.string() + ")";
}

BuildSetup buildSetupFor(const fs::path& root, const fs::path& build_dir) {
  BuildSetup s;
  s.root = canonicalOr(root);
  s.build_dir = canonicalOr(build_dir);
  s.cache_dir = fs::temp_directory_path() /
                ("shadelab-view-" + std::to_string(getuid())) /
                std::to_string(std::hash<std::string>{}(s.root.string()));
  const std::string configured = cachedSourceDir(build_dir);
  s.kind = !configured.empty() && canonicalOr(configured) == s.root ? BuildSetup::Kind::CMake
                                                                     : BuildSetup::Kind::Direct;
  s.module = s.kind == BuildSetup::Kind::CMake ? s.build_dir / "modules" / "shadelab_exercises.so"
                                               : s.cache_dir / "shadelab_exercises.so";
  // The build's own module recipe (cmake/ModuleRecipe.cmake), plus plain
  // diagnostics: the window shows the compiler's text as it is.
  const grader::ModuleRecipe& recipe = grader::moduleRecipe();
  s.compiler = recipe.compiler;
  s.flags = recipe.flags;
  s.flags.push_back("-fdiagnostics-color=never");
  s.include_dirs = recipe.include_dirs;
  s.entry_sources = recipe.entry_sources;
  return s;
}

std::vector<fs::path> watchedSources(const fs::path& root) {
  std::vector<fs::path> files;
  std::error_code error;
  const fs::path dir = root / "exercises";
  if (!fs::is_directory(dir, error)) return files;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_regular_file(error) && isSource(it->path())) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

SourceWatcher::SourceWatcher(fs::path root) : root_(std::move(root)), current_(signature()), pending_(current_) {}

std::string SourceWatcher::signature() const {
  std::string s;
  for (const fs::path& file : watchedSources(root_)) {
    std::error_code error;
    const auto size = fs::file_size(file, error);
    s += file.string() + '\t' + std::to_string(mtime(file).time_since_epoch().count()) + '\t' +
         std::to_string(error ? 0 : size) + '\n';
  }
  return s;
}

bool SourceWatcher::changed() {
  const std::string now = signature();
  if (now == current_) {
    pending_ = now;
    return false;
  }
  if (now != pending_) {  // still changing: wait for one more poll
    pending_ = now;
    return false;
  }
  current_ = now;
  return true;
}

fs::file_time_type SourceWatcher::newest() const {
  fs::file_time_type t = fs::file_time_type::min();
  for (const fs::path& file : watchedSources(root_)) t = std::max(t, mtime(file));
  return t;
}

ModuleBuilder::ModuleBuilder(BuildSetup setup) : setup_(std::move(setup)) {}

ModuleBuilder::~ModuleBuilder() {
  if (thread_.joinable()) thread_.join();
}

void ModuleBuilder::request() {
  std::lock_guard lock(mutex_);
  if (busy_) {
    again_ = true;
    return;
  }
  if (thread_.joinable()) thread_.join();
  busy_ = true;
  again_ = false;
  started_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this] { run(); });
}

void ModuleBuilder::run() {
  while (true) {
    BuildResult r = buildNow();
    std::lock_guard lock(mutex_);
    result_ = std::move(r);
    if (!again_) {
      busy_ = false;
      return;
    }
    again_ = false;
    started_ = std::chrono::steady_clock::now();
  }
}

bool ModuleBuilder::busy() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

double ModuleBuilder::elapsed() const {
  std::lock_guard lock(mutex_);
  if (!busy_) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::optional<BuildResult> ModuleBuilder::take() {
  std::lock_guard lock(mutex_);
  std::optional<BuildResult> r = std::move(result_);
  result_.reset();
  return r;
}

const UncompiledExercise* BuildResult::uncompiledExercise(const std::string& exercise) const {
  for (const UncompiledExercise& u : uncompiled)
    if (u.exercise == exercise) return &u;
  return nullptr;
}

BuildResult ModuleBuilder::buildNow() const {
  const auto start = std::chrono::steady_clock::now();
  BuildResult r = setup_.kind == BuildSetup::Kind::CMake ? buildWithCMake() : buildDirect();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

BuildResult ModuleBuilder::buildWithCMake() const {
  BuildResult r;
  r.module = setup_.module;
  const CommandOutput out = runCommand(shellQuote(SHADELAB_VIEW_CMAKE) + " --build " +
                                       shellQuote(setup_.build_dir.string()) + " --target shadelab_exercises");
  r.ok = out.status == 0 && fs::exists(setup_.module);
  r.output = out.output;
  if (r.ok) return r;
  r.output += "\n(the build exited with status " + std::to_string(out.status) + ")\n";
  // Some source did not compile: built file by file, the other exercises still run.
  BuildResult each = buildDirect();
  if (!each.ok || each.uncompiled.empty()) return r;  // not a compile error of one exercise
  each.output = "cmake --build failed; built each source on its own instead:\n" + each.output;
  return each;
}

namespace {

// Bit N of the stub mask for exercise folder "NN_name"; 0 without a number.
unsigned exerciseBit(const std::string& folder) {
  unsigned number = 0;
  std::size_t i = 0;
  for (; i < folder.size() && i < 2 && std::isdigit(static_cast<unsigned char>(folder[i])); ++i)
    number = number * 10 + static_cast<unsigned>(folder[i] - '0');
  return i == 0 || number >= 32 ? 0u : 1u << number;
}

}  // namespace

// One object per source, rebuilt when its source, a student header or a framework header is newer.
BuildResult ModuleBuilder::buildDirect() const {
  BuildResult r;
  r.module = setup_.cache_dir / "shadelab_exercises.so";  // setup_.module in direct mode; cmake's stays its own
  std::error_code error;
  const fs::path exercises = setup_.root / "exercises";
  const fs::path objects = setup_.cache_dir / "obj";
  fs::create_directories(objects, error);
  if (error) {
    r.output = "cannot create " + objects.string() + ": " + error.message() + "\n";
    return r;
  }
  std::string common = shellQuote(setup_.compiler);
  for (const std::string& flag : setup_.flags) common += " " + shellQuote(flag);
  for (const fs::path& dir : setup_.include_dirs) common += " -I" + shellQuote(dir.string());
  {  // other flags than last time: every object is stale
    const fs::path stamp = setup_.cache_dir / "flags.txt";
    std::ifstream in(stamp);
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() != common) {
      for (const auto& entry : fs::directory_iterator(objects, error)) fs::remove(entry.path(), error);
      std::ofstream(stamp) << common;
    }
  }
  // The framework's own headers (the API, the module tables) are inputs of every
  // object too: after an update of the framework, cached objects are stale.
  fs::file_time_type newest_api = fs::file_time_type::min();
  for (const fs::path& dir : setup_.include_dirs) {
    if (!fs::is_directory(dir / "shadelab", error)) continue;
    for (auto it = fs::recursive_directory_iterator(dir / "shadelab", error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error))
      newest_api = std::max(newest_api, mtime(it->path()));
  }
  fs::file_time_type newest_header = newest_api;
  std::vector<fs::path> sources;
  for (const fs::path& file : watchedSources(setup_.root)) {
    if (file.extension() == ".h" || file.extension() == ".hpp") newest_header = std::max(newest_header, mtime(file));
    // The module takes the sources directly in an exercise's folder, as exercises/CMakeLists.txt lists them.
    else if (file.parent_path().parent_path() == exercises) sources.push_back(file);
  }
  if (sources.empty()) {
    r.output = "no exercise sources (*.cpp) under " + exercises.string() + "\n";
    return r;
  }
  // Compiles into `object` unless that is newer than its inputs; false when it does not compile.
  // Student sources compile from exercises/, so messages name them as "02_lighting/lighting.cpp".
  const auto compile = [&](const fs::path& source, const fs::path& object, bool student,
                           const std::string& extra) {
    const auto built = mtime(object);
    if (fs::exists(object, error) && built >= mtime(source) && built >= (student ? newest_header : newest_api))
      return true;
    const fs::path shown = student ? source.lexically_relative(exercises) : source.filename();
    r.output += "compiling " + shown.string() + "\n";
    const fs::path partial = object.string() + "." + std::to_string(getpid()) + ".tmp";
    const std::string command =
        (student ? "cd " + shellQuote(exercises.string()) + " && " : std::string()) + common + extra + " -c " +
        shellQuote(student ? shown.string() : source.string()) + " -o " + shellQuote(partial.string());
    const CommandOutput out = runCommand(command);
    r.output += out.output;
    if (out.status != 0) {
      if (student) {
        const std::string exercise = shown.begin()->string();
        if (r.uncompiledExercise(exercise) == nullptr)
          r.uncompiled.push_back({exercise, shown.string(), grader::firstCompilerError(out.output)});
      }
      fs::remove(partial, error);
      fs::remove(object, error);
      return false;
    }
    fs::rename(partial, object, error);
    return true;
  };
  std::vector<std::pair<std::string, fs::path>> student_objects;  // exercise folder, object
  for (const fs::path& source : sources) {
    const fs::path relative = source.lexically_relative(exercises);
    std::string name = relative.string();
    std::replace(name.begin(), name.end(), '/', '_');
    const fs::path object = objects / (name + ".o");
    if (compile(source, object, true, "")) student_objects.emplace_back(relative.begin()->string(), object);
  }
  // An exercise the recipe lists with no source at all links as stubs too.
  for (const std::string& listed : grader::moduleRecipe().sources) {
    const std::string exercise = fs::path(listed).begin()->string();
    const bool present = std::any_of(sources.begin(), sources.end(), [&](const fs::path& s) {
      return s.lexically_relative(exercises).begin()->string() == exercise;
    });
    if (!present && r.uncompiledExercise(exercise) == nullptr)
      r.uncompiled.push_back({exercise, "", "no source file in exercises/" + exercise + "/"});
  }
  unsigned stubbed = 0;
  for (const UncompiledExercise& u : r.uncompiled) {
    const unsigned bit = exerciseBit(u.exercise);
    if (bit == 0) {
      r.output += "\nthe build failed: fix the errors above and save; the viewer rebuilds on its own\n";
      return r;
    }
    stubbed |= bit;
  }
  // The framework's entry files do not change with the student's code: one set of
  // objects per compiler command line, shared by every root.
  fs::path entries = setup_.cache_dir.parent_path() / ("entries-" + std::to_string(std::hash<std::string>{}(common)));
  fs::create_directories(entries, error);
  if (error) entries = objects;
  std::vector<fs::path> link_objects;
  bool entries_ok = true;
  for (const fs::path& entry : setup_.entry_sources) {
    // The table entry with the uncompiled exercises stubbed (framework/module/tables_entry.cpp).
    const bool stub_tables = stubbed != 0 && entry.filename() == "tables_entry.cpp";
    const std::string suffix = stub_tables ? ".stubbed-" + std::to_string(stubbed) : "";
    const fs::path object = entries / (entry.stem().string() + suffix + ".o");
    link_objects.push_back(object);
    const std::string define = stub_tables ? " -DSHADELAB_STUBBED_EXERCISES=" + std::to_string(stubbed) + "u" : "";
    entries_ok = compile(entry, object, false, define) && entries_ok;
  }
  if (!entries_ok) {
    r.output += "\nthe framework's module entry files did not compile\n";
    return r;
  }
  for (const auto& [exercise, object] : student_objects)
    if (r.uncompiledExercise(exercise) == nullptr) link_objects.push_back(object);
  const std::string partial_module = r.module.string() + "." + std::to_string(getpid()) + ".tmp";
  std::string link = shellQuote(setup_.compiler) + " -shared -o " + shellQuote(partial_module);
  for (const fs::path& object : link_objects) link += " " + shellQuote(object.string());
  const CommandOutput out = runCommand(link);
  r.output += out.output;
  if (out.status != 0) {
    r.output += "\nlinking the module failed\n";
    return r;
  }
  fs::rename(partial_module, r.module, error);
  if (error) {
    r.output += "cannot move the module into place: " + error.message() + "\n";
    return r;
  }
  r.ok = true;
  for (const UncompiledExercise& u : r.uncompiled)
    r.output += "\n" + u.exercise + " runs as stubs: " + u.describe() + ". Fix it and save; the viewer rebuilds on its own.\n";
  if (r.output.empty()) r.output = "up to date\n";
  return r;
}

}  // namespace shadelab::viewer

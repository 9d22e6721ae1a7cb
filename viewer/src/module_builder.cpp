#include "module_builder.h"

#include "shadelab/grader/module_recipe.h"
#include "shadelab_view_build_config.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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
  FILE* pipe = popen(("LC_ALL=C " + command + " 2>&1").c_str(), "r");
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
  const std::string configured = cachedSourceDir(build_dir);
  if (!configured.empty() && canonicalOr(configured) == s.root) {
    s.kind = BuildSetup::Kind::CMake;
    s.module = s.build_dir / "modules" / "shadelab_exercises.so";
    return s;
  }
  s.kind = BuildSetup::Kind::Direct;
  s.cache_dir = fs::temp_directory_path() /
                ("shadelab-view-" + std::to_string(getuid())) /
                std::to_string(std::hash<std::string>{}(s.root.string()));
  s.module = s.cache_dir / "shadelab_exercises.so";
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

BuildResult ModuleBuilder::buildNow() const {
  const auto start = std::chrono::steady_clock::now();
  BuildResult r;
  r.module = setup_.module;
  const auto finish = [&] {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  if (setup_.kind == BuildSetup::Kind::CMake) {
    const CommandOutput out = runCommand(shellQuote(SHADELAB_VIEW_CMAKE) + " --build " +
                                         shellQuote(setup_.build_dir.string()) + " --target shadelab_exercises");
    r.ok = out.status == 0 && fs::exists(setup_.module);
    r.output = out.output;
    if (out.status != 0) r.output += "\n(the build exited with status " + std::to_string(out.status) + ")\n";
    return finish();
  }

  // direct: one object per source, rebuilt when its source (or any student header) is newer.
  std::error_code error;
  const fs::path objects = setup_.cache_dir / "obj";
  fs::create_directories(objects, error);
  if (error) {
    r.output = "cannot create " + objects.string() + ": " + error.message() + "\n";
    return finish();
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
  fs::file_time_type newest_header = fs::file_time_type::min();
  std::vector<fs::path> sources;
  for (const fs::path& file : watchedSources(setup_.root)) {
    if (file.extension() == ".h" || file.extension() == ".hpp") newest_header = std::max(newest_header, mtime(file));
    // The module takes the sources directly in an exercise's folder, as exercises/CMakeLists.txt lists them.
    else if (file.parent_path().parent_path() == setup_.root / "exercises") sources.push_back(file);
  }
  if (sources.empty()) {
    r.output = "no exercise sources (*.cpp) under " + (setup_.root / "exercises").string() + "\n";
    return finish();
  }
  std::vector<fs::path> object_files;
  bool ok = true;
  const auto compile = [&](const fs::path& source, const fs::path& folder, const std::string& name, bool student) {
    const fs::path object = folder / (name + ".o");
    object_files.push_back(object);
    const auto built = mtime(object);
    if (fs::exists(object, error) && built >= mtime(source) && (!student || built >= newest_header)) return;
    const fs::path shown = student ? source.lexically_relative(setup_.root) : source.filename();
    r.output += "compiling " + shown.string() + "\n";
    const fs::path partial = folder / (name + ".o." + std::to_string(getpid()) + ".tmp");
    const CommandOutput out =
        runCommand(common + " -c " + shellQuote(source.string()) + " -o " + shellQuote(partial.string()));
    r.output += out.output;
    if (out.status != 0) {
      ok = false;
      fs::remove(partial, error);
      fs::remove(object, error);
      return;
    }
    fs::rename(partial, object, error);
  };
  for (const fs::path& source : sources) {
    std::string name = source.lexically_relative(setup_.root / "exercises").string();
    std::replace(name.begin(), name.end(), '/', '_');
    compile(source, objects, name, true);
  }
  // The framework's entry files do not change with the student's code: one set of
  // objects per compiler command line, shared by every root.
  fs::path entries = setup_.cache_dir.parent_path() / ("entries-" + std::to_string(std::hash<std::string>{}(common)));
  fs::create_directories(entries, error);
  if (error) entries = objects;
  for (const fs::path& entry : setup_.entry_sources) compile(entry, entries, entry.stem().string(), false);
  if (!ok) {
    r.output += "\nthe build failed: fix the errors above and save; the viewer rebuilds on its own\n";
    return finish();
  }
  const std::string partial_module = setup_.module.string() + "." + std::to_string(getpid()) + ".tmp";
  std::string link = shellQuote(setup_.compiler) + " -shared -o " + shellQuote(partial_module);
  for (const fs::path& object : object_files) link += " " + shellQuote(object.string());
  const CommandOutput out = runCommand(link);
  r.output += out.output;
  if (out.status != 0) {
    r.output += "\nlinking the module failed\n";
    return finish();
  }
  fs::rename(partial_module, setup_.module, error);
  if (error) {
    r.output += "cannot move the module into place: " + error.message() + "\n";
    return finish();
  }
  r.ok = true;
  if (r.output.empty()) r.output = "up to date\n";
  return finish();
}

}  // namespace shadelab::viewer

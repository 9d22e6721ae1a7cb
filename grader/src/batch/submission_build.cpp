#include "batch/submission_build.h"

#include "isolation/jail.h"
#include "isolation/process.h"
#include "shadelab/grader/module_recipe.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

namespace {

// Where the compiler sees each folder: fixed paths in the jail (so that the
// precompiled header, built in there, matches every submission's build), the
// staging folders themselves without it.
struct Paths {
  std::string include, module, cache, src, work;
};

Paths pathsFor(const BuildConfig& c, const fs::path& src, const fs::path& work) {
  if (c.bwrap) return {"/shadelab/include", "/shadelab/module", "/shadelab/cache", "/shadelab/src", "/shadelab/work"};
  return {(c.cache / "include").string(), (c.cache / "module").string(), (c.cache / "objects").string(), src.string(),
          work.string()};
}

// One compiler run: limits, its own user (as root), the jail with bwrap.
CommandResult compile(const BuildConfig& c, const Paths& p, std::vector<std::string> args,
                      const std::vector<std::pair<fs::path, std::string>>& read_only,
                      const std::vector<std::pair<fs::path, std::string>>& writable, const std::string& cwd) {
  Jail jail;
  jail.cpu_seconds = 120;
  jail.address_space = 4ull << 30;
  jail.file_size = 512ull << 20;
  jail.read_only = read_only;
  jail.writable = writable;
  jail.chdir = cwd;
  if (geteuid() == 0) jail.uid = jailUser();
  // The writable folder belongs to the compiler's user for this run.
  for (const auto& [host, inside] : writable)
    if (jail.uid != 0 && (chown(host.c_str(), jail.uid, jail.uid) != 0 || chmod(host.c_str(), 0755) != 0))
      throw std::runtime_error("cannot hand " + host.string() + " to the compiler's user");
  args.insert(args.begin(), {c.compiler});
  args.insert(args.begin() + 1, c.flags.begin(), c.flags.end());
  args.insert(args.begin() + 1 + static_cast<long>(c.flags.size()), "-I" + p.include);
  const auto command = c.bwrap ? jailCommand(jail, args) : limitsCommand(jail, args);
  CommandResult r = runCommand(command, {c.bwrap ? fs::path() : fs::path(cwd), 180});
  if (jail.uid != 0) killUserProcesses(jail.uid);  // without bwrap's pid namespace
  return r;
}

fs::path pchHeader(const Paths& p) { return fs::path(p.cache) / "shadelab_api_pch.h"; }

// The object a listed source compiles to, named after its folder and file
// (01_color/color.cpp -> 01_color_color.o), with a prefix for the stubs'.
std::string objectName(const std::string& rel, const std::string& prefix = "") {
  return prefix + fs::path(rel).parent_path().string() + "_" + fs::path(rel).stem().string() + ".o";
}

// The submission's listed sources and every header beside them (its own
// helpers): plain copies, readable. A source it lacks is not staged; its
// exercise's prebuilt stub object is linked instead.
std::string stageSources(const BuildConfig& c, const fs::path& exercises, const fs::path& into) {
  std::string log;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(exercises, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file() || it->is_symlink()) continue;
    const std::string ext = it->path().extension().string();
    if (ext != ".h" && ext != ".hpp") continue;
    const fs::path target = into / fs::relative(it->path(), exercises);
    fs::create_directories(target.parent_path());
    fs::copy_file(it->path(), target, fs::copy_options::overwrite_existing);
  }
  for (const auto& rel : c.sources) {
    const fs::path source = exercises / rel;
    if (!fs::is_regular_file(source) || fs::is_symlink(source)) {  // buildSubmission links its prebuilt stub
      log += rel + ": not in the submission; the exercise's stub is used (its scenes are \"not implemented\")\n";
      continue;
    }
    fs::create_directories((into / rel).parent_path());
    fs::copy_file(source, into / rel, fs::copy_options::overwrite_existing);
  }
  for (auto it = fs::recursive_directory_iterator(into, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    makeReadable(it->path(), it->is_directory());
  makeReadable(into, true);
  return log;
}

}  // namespace

BuildConfig defaultBuildConfig(const fs::path& root, const fs::path& cache) {
  BuildConfig c;
  const ModuleRecipe& recipe = moduleRecipe();
  c.compiler = recipe.compiler;
  c.flags = recipe.flags;
  c.include_dir = root / "framework" / "include";
  // The entry sources of the repository being graded (root), by the recipe's names.
  for (const auto& e : recipe.entry_sources) c.entry_sources.push_back(root / "framework" / "module" / e.filename());
  c.sources = recipe.sources;
  c.stubs = root / "exercises";
  c.cache = cache;
  return c;
}

void prepareBuildCache(const BuildConfig& c) {
  const fs::path stamp = c.cache / "ready";
  if (fs::exists(stamp)) return;
  // Copies of what the compiler may read: the API headers, the entry sources.
  fs::create_directories(c.cache / "objects");
  fs::copy(c.include_dir, c.cache / "include", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::create_directories(c.cache / "module");
  for (const auto& source : c.entry_sources)
    fs::copy_file(source, c.cache / "module" / source.filename(), fs::copy_options::overwrite_existing);
  for (const auto& rel : c.sources) {  // each exercise's stub, for a source that does not compile
    fs::create_directories((c.cache / "module" / "stubs" / rel).parent_path());
    fs::copy_file(c.stubs / rel, c.cache / "module" / "stubs" / rel, fs::copy_options::overwrite_existing);
  }
  for (const auto& e : fs::recursive_directory_iterator(c.cache)) makeReadable(e.path(), e.is_directory());
  const Paths p = pathsFor(c, {}, {});
  // The exercise API in one precompiled header: each submission's sources
  // start from it instead of parsing the API headers, GLM and the STL again.
  {
    std::ofstream pch(c.cache / "objects" / "shadelab_api_pch.h");
    pch << "// Precompiled for batch builds: every header a submission's sources see first.\n#pragma once\n";
    for (const auto& e : fs::directory_iterator(c.include_dir / "shadelab" / "api"))
      if (e.path().extension() == ".h") pch << "#include \"shadelab/api/" << e.path().filename().string() << "\"\n";
    pch << "#include <algorithm>\n#include <cmath>\n#include <cstdint>\n#include <limits>\n#include <vector>\n";
  }
  makeReadable(c.cache / "objects" / "shadelab_api_pch.h");
  const std::vector<std::pair<fs::path, std::string>> read_only = {{c.cache / "include", p.include},
                                                                   {c.cache / "module", p.module}};
  const std::vector<std::pair<fs::path, std::string>> writable = {{c.cache / "objects", p.cache}};
  const CommandResult header = compile(
      c, p, {"-x", "c++-header", pchHeader(p).string(), "-o", pchHeader(p).string() + ".gch"}, read_only, writable, p.cache);
  if (header.exit_code != 0) throw std::runtime_error("the precompiled header does not build:\n" + header.output);
  for (const auto& source : c.entry_sources) {
    const std::string in = (fs::path(p.module) / source.filename()).string();
    const std::string object = (fs::path(p.cache) / (source.stem().string() + ".o")).string();
    const CommandResult r = compile(c, p, {"-c", in, "-o", object}, read_only, writable, p.cache);
    if (r.exit_code != 0) throw std::runtime_error(source.string() + " does not build:\n" + r.output);
  }
  for (const auto& rel : c.sources) {
    const std::string object = (fs::path(p.cache) / objectName(rel, "stub_")).string();
    const CommandResult r = compile(c, p, {"-include", pchHeader(p).string(), "-c", (fs::path(p.module) / "stubs" / rel).string(),
                                           "-o", object}, read_only, writable, p.cache);
    if (r.exit_code != 0) throw std::runtime_error("the stub " + rel + " does not build:\n" + r.output);
  }
  std::ofstream(stamp) << "ok\n";
}

BuildResult buildSubmission(const BuildConfig& c, const fs::path& exercises, const fs::path& work) {
  const auto start = std::chrono::steady_clock::now();
  BuildResult result;
  fs::create_directories(work);
  const fs::path staging = makeStagingFolder("build");
  const fs::path src = staging / "src", out = staging / "out";
  fs::create_directories(out);
  result.log = stageSources(c, exercises, src);
  const Paths p = pathsFor(c, src, out);
  const std::vector<std::pair<fs::path, std::string>> read_only = {
      {c.cache / "include", p.include}, {c.cache / "objects", p.cache}, {src, p.src}};
  const std::vector<std::pair<fs::path, std::string>> writable = {{out, p.work}};
  std::vector<std::string> objects;
  for (const auto& rel : c.sources) {
    if (!fs::exists(src / rel)) {  // not submitted (stageSources said so): the stub, compiled once per run
      objects.push_back((fs::path(p.cache) / objectName(rel, "stub_")).string());
      continue;
    }
    // Relative to the sources' folder: the log names the student's own paths.
    const std::string object = (fs::path(p.work) / objectName(rel)).string();
    const CommandResult r =
        compile(c, p, {"-include", pchHeader(p).string(), "-c", rel, "-o", object}, read_only, writable, p.src);
    if (r.exit_code != 0) {
      const std::string why = r.timed_out ? "the compiler did not finish in 180 s" : firstCompilerError(r.output);
      result.failed.push_back({rel, fs::path(rel).parent_path().string(), why});
      result.log += "$ compiling " + rel + " (failed: its stub is used instead; its exercise scores 0)\n" +
                    (r.timed_out ? why + "\n" : r.output);
      objects.push_back((fs::path(p.cache) / objectName(rel, "stub_")).string());
      continue;
    }
    if (!r.output.empty()) result.log += "$ compiling " + rel + " (warnings)\n" + r.output;
    objects.push_back(object);
  }
  std::vector<std::string> link = {"-shared", "-o", (fs::path(p.work) / "module.so").string()};
  link.insert(link.end(), objects.begin(), objects.end());
  for (const auto& e : c.entry_sources) link.push_back((fs::path(p.cache) / (e.stem().string() + ".o")).string());
  const CommandResult linked = compile(c, p, link, read_only, writable, p.work);
  const bool ok = linked.exit_code == 0;
  if (!ok) result.log += "$ linking\n" + linked.output;
  // The module comes out as the grader's own file; the staging goes.
  result.module = work / "module.so";
  if (ok) {
    fs::copy_file(out / "module.so", result.module, fs::copy_options::overwrite_existing);
    makeReadable(result.module);
  }
  std::error_code ec;
  fs::remove_all(staging, ec);
  result.ok = ok;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab::grader::detail

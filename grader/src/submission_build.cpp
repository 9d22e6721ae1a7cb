#include "submission_build.h"

#include "process.h"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, '|');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A compiler can be made to read any file (#include "/abs/path", .incbin):
// it runs with the same limits as other untrusted work, inside the sandbox.
CommandLimits compileLimits(const fs::path& cwd) { return {cwd, 180, 120, 4ull << 30, 512ull << 20}; }

std::vector<std::string> command(const BuildConfig& c, std::vector<std::string> tail) {
  std::vector<std::string> args = c.sandbox;
  args.push_back(c.compiler);
  args.insert(args.end(), c.flags.begin(), c.flags.end());
  args.push_back("-I" + c.include_dir.string());
  args.insert(args.end(), tail.begin(), tail.end());
  return args;
}

fs::path pchHeader(const BuildConfig& c) { return c.cache / "shadelab_api_pch.h"; }

}  // namespace

BuildConfig defaultBuildConfig(const fs::path& root, const fs::path& cache) {
  BuildConfig c;
  c.compiler = SHADELAB_CXX_COMPILER;
  std::stringstream flags(SHADELAB_MODULE_FLAGS);
  for (std::string flag; flags >> flag;) c.flags.push_back(flag);
  c.include_dir = root / "framework" / "include";
  for (const auto& s : split(SHADELAB_MODULE_ENTRY)) c.entry_sources.push_back(root / "framework" / "module" / s);
  c.sources = split(SHADELAB_EXERCISE_SOURCES);
  c.stubs = root / "exercises";
  c.cache = cache;
  return c;
}

void prepareBuildCache(const BuildConfig& c) {
  fs::create_directories(c.cache);
  const fs::path stamp = c.cache / "ready";
  if (fs::exists(stamp)) return;
  // The exercise API in one precompiled header: each submission's sources
  // start from it instead of parsing the API headers, GLM and the STL again.
  {
    std::ofstream pch(pchHeader(c));
    pch << "// Precompiled for batch builds: every header a submission's sources see first.\n#pragma once\n";
    for (const auto& e : fs::directory_iterator(c.include_dir / "shadelab" / "api"))
      if (e.path().extension() == ".h") pch << "#include \"shadelab/api/" << e.path().filename().string() << "\"\n";
    pch << "#include <algorithm>\n#include <cmath>\n#include <cstdint>\n#include <limits>\n#include <vector>\n";
  }
  const CommandResult header = runCommand(command(c, {"-x", "c++-header", pchHeader(c).string(), "-o",
                                                      pchHeader(c).string() + ".gch"}),
                                          compileLimits(c.cache));
  if (header.exit_code != 0) throw std::runtime_error("the precompiled header does not build:\n" + header.output);
  for (const auto& source : c.entry_sources) {
    const fs::path object = c.cache / (source.stem().string() + ".o");
    const CommandResult r = runCommand(command(c, {"-c", source.string(), "-o", object.string()}), compileLimits(c.cache));
    if (r.exit_code != 0) throw std::runtime_error(source.string() + " does not build:\n" + r.output);
  }
  std::ofstream(stamp) << "ok\n";
}

BuildResult buildSubmission(const BuildConfig& c, const fs::path& exercises, const fs::path& work) {
  const auto start = std::chrono::steady_clock::now();
  BuildResult result;
  fs::create_directories(work);
  std::vector<std::string> objects;
  bool ok = true;
  for (const auto& rel : c.sources) {
    fs::path source = exercises / rel;
    if (!fs::is_regular_file(source)) {
      result.log += rel + ": not in the submission; the exercise's stub is used (its scenes are \"not implemented\")\n";
      source = c.stubs / rel;
    }
    const fs::path object = work / (fs::path(rel).parent_path().string() + "_" + fs::path(rel).stem().string() + ".o");
    const CommandResult r = runCommand(
        command(c, {"-include", pchHeader(c).string(), "-c", source.string(), "-o", object.string()}),
        compileLimits(work));
    if (r.exit_code != 0) {
      ok = false;
      result.log += "$ compiling " + rel + "\n" + (r.timed_out ? "the compiler did not finish in 180 s\n" : r.output);
    } else if (!r.output.empty()) {
      result.log += "$ compiling " + rel + " (warnings)\n" + r.output;
    }
    objects.push_back(object.string());
  }
  if (ok) {
    std::vector<std::string> link = {"-shared", "-o", (work / "module.so").string()};
    link.insert(link.end(), objects.begin(), objects.end());
    for (const auto& e : c.entry_sources) link.push_back((c.cache / (e.stem().string() + ".o")).string());
    const CommandResult r = runCommand(command(c, link), compileLimits(work));
    if (r.exit_code != 0) {
      ok = false;
      result.log += "$ linking\n" + r.output;
    }
  }
  result.ok = ok;
  result.module = work / "module.so";
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab::grader::detail

// Building a submission into an implementation module from its own files only
// (internal to the batch grader). The framework's module entry points and a
// precompiled header of the exercise API are built once per batch; a
// submission then compiles just its own sources against them.
//
// The compiler reads whatever a source names (#include "/abs/path", .incbin),
// so it runs like student code (docs/isolation.md, "Building"): as a user of
// its own, with limits, and with bwrap in a jail that holds only the system,
// copies of the API headers and the prebuilt pieces, and a copy of the
// submission's sources. Nothing of the repository, the build, --out or the
// other submissions exists in there.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader::detail {

struct BuildConfig {
  std::string compiler;                  // CMAKE_CXX_COMPILER
  std::vector<std::string> flags;        // the flags CMake builds modules with
  std::filesystem::path include_dir;     // framework/include
  std::vector<std::filesystem::path> entry_sources;  // framework/module/*.cpp
  std::vector<std::string> sources;      // the exercise sources, relative: 01_color/color.cpp, ...
  std::filesystem::path stubs;           // the repository's exercises/, for a source a submission lacks
  std::filesystem::path cache;           // a staging folder (jail.h): API headers, entry objects, the precompiled header
  bool bwrap = false;                    // compile in the jail (else limits and, as root, a user of its own)
};

// This build of the grader: compiler, flags and sources from CMake.
BuildConfig defaultBuildConfig(const std::filesystem::path& root, const std::filesystem::path& cache);

// A source of the submission that did not compile: its stub was built in its
// place, so the other exercises still grade (docs/batch.md, "Compile errors").
struct SourceFailure {
  std::string source;       // as listed: "02_lighting/lighting.cpp"
  std::string exercise;     // its folder: "02_lighting"
  std::string first_error;  // the compiler's first error line, or why it stopped
};

struct BuildResult {
  bool ok = false;                    // the module was linked
  std::filesystem::path module;
  std::string log;                    // the compiler's own words, and which stubs were used
  std::vector<SourceFailure> failed;  // sources replaced by their stubs (ok may still be true)
  double seconds = 0;
};

// Copies the API headers into config.cache and builds the entry objects, the
// precompiled header and each exercise's stub there, unless already done. Throws
// std::runtime_error when the framework itself does not build.
void prepareBuildCache(const BuildConfig& config);

// Compiles each of the submission's sources (in `exercises`) on its own and
// links work/module.so; a source that does not compile is replaced by its
// stub's object and listed in `failed`. ok is false only when linking fails.
BuildResult buildSubmission(const BuildConfig& config, const std::filesystem::path& exercises,
                            const std::filesystem::path& work);

}  // namespace shadelab::grader::detail

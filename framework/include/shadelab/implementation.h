// Framework internals: students need not read this.
// One implementation of the exercise API (the student's exercises/, the
// instructor's solutions/, or a submission), loaded as a module with dlopen.
#pragma once

#include "shadelab/module/exercises.h"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

class ImplementationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Implementation {
 public:
  // Loads the GL library first (a module's gl* symbols bind to it), then the
  // module. Throws ImplementationError naming the file and what to do.
  static std::unique_ptr<Implementation> load(const std::filesystem::path& module);
  ~Implementation();
  Implementation(const Implementation&) = delete;
  Implementation& operator=(const Implementation&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // From now on every call through the tables is recorded, and takeCalls()
  // returns the task tags called so far ("EX2.7 shade"), in declaration
  // order, and forgets them. What the framework called for a scene, not what
  // the module's functions call among themselves. One recording
  // Implementation per process (the scene child's), on any thread.
  void recordCalls();
  static std::vector<std::string> takeCalls();
  // Fault localisation (docs/mistakes.md, "Which function"): from now on the
  // framework calls `donor`'s entry for each named function ("EX2.3
  // phongSpecular") instead of this module's; the module's own functions
  // still call their own. Before recordCalls. One per process (the scene
  // child's). Throws ImplementationError for a name that is not declared.
  void substitute(std::unique_ptr<Implementation> donor, const std::vector<std::string>& functions);
  // ex01(), ex02(), ...: each exercise's table (shadelab/module/exercises.h).
#define SHADELAB_TABLE_GETTER(number, ns, Table, FUNCTIONS) \
  const Table& ns() const { return *ns##_; }
  SHADELAB_EXERCISES(SHADELAB_TABLE_GETTER)
#undef SHADELAB_TABLE_GETTER

 private:
  Implementation() = default;
  template <typename Table>
  const Table* table(const char* symbol) const;
  std::filesystem::path path_;
  void* handle_ = nullptr;
  std::unique_ptr<Implementation> donor_;  // kept loaded while its entries are in the tables
#define SHADELAB_TABLE_POINTER(number, ns, Table, FUNCTIONS) const Table* ns##_ = nullptr;
  SHADELAB_EXERCISES(SHADELAB_TABLE_POINTER)
#undef SHADELAB_TABLE_POINTER
};

// Every declared function's tag and name ("EX2.7 shade"), in declaration
// order (shadelab/module/exercises.h).
std::vector<std::string> declaredFunctions();

// Where `exercises`, `solutions` or an explicit path to a .so resolves to.
// `modules_dir` is the build's modules/ folder.
std::filesystem::path resolveImplementation(const std::string& name_or_path,
                                            const std::filesystem::path& modules_dir);

}  // namespace shadelab

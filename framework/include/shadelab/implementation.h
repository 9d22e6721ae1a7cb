// Framework internals: students need not read this.
// One implementation of the exercise API (the student's exercises/, the
// instructor's solutions/, or a submission), loaded as a module with dlopen.
#pragma once

#include "shadelab/module/ex01_table.h"
#include "shadelab/module/ex02_table.h"
#include "shadelab/module/ex03_table.h"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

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
  const Ex01Table& ex01() const { return *ex01_; }
  const Ex02Table& ex02() const { return *ex02_; }
  const Ex03Table& ex03() const { return *ex03_; }

 private:
  Implementation() = default;
  template <typename Table>
  const Table* table(const char* symbol) const;
  std::filesystem::path path_;
  void* handle_ = nullptr;
  const Ex01Table* ex01_ = nullptr;
  const Ex02Table* ex02_ = nullptr;
  const Ex03Table* ex03_ = nullptr;
};

// Where `exercises`, `solutions` or an explicit path to a .so resolves to.
// `modules_dir` is the build's modules/ folder.
std::filesystem::path resolveImplementation(const std::string& name_or_path,
                                            const std::filesystem::path& modules_dir);

}  // namespace shadelab

// How this build compiles an implementation module: the compiler, its flags,
// the API's include folders, the module entry sources and the exercise
// sources. Written once, by cmake/ModuleRecipe.cmake; CMake's module targets,
// batch grading and the viewer's rebuild all compile with it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader {

struct ModuleRecipe {
  std::string compiler;                                  // CMAKE_CXX_COMPILER
  std::vector<std::string> flags;                        // in CMake's order, without -I, -c, -o
  std::vector<std::filesystem::path> include_dirs;       // the API's (framework/include, GL)
  std::vector<std::filesystem::path> entry_sources;      // framework/module/*.cpp, absolute
  std::vector<std::string> sources;                      // exercise sources, relative: 01_color/color.cpp
};

const ModuleRecipe& moduleRecipe();

// The first line of a compiler's output that states an error ("file:line:col:
// error: ..." or "fatal error") in the student's own files, else in any file,
// else the first non-empty line. Batch grading and the viewer name a source
// that does not compile by it.
std::string firstCompilerError(const std::string& output);

}  // namespace shadelab::grader

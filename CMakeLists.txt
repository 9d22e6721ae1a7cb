cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo with -g1: line tables and function names (a backtrace names the
# file and line) without variable descriptions, which -O2 mostly optimizes out
# anyway. Full -g made every compile about a third slower, and a batch grade
# waits on the compiler (docs/performance.md); `cmake --preset debug` is the
# build to step through with gdb.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO_INIT "-O2 -g1 -DNDEBUG")
project(shadelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHADELAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHADELAB_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/ImplementationModule.cmake)

# Where the executables look for exercises/, solutions/ and the built modules.
set(SHADELAB_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(framework)
add_subdirectory(exercises)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/solutions/CMakeLists.txt")
  add_subdirectory(solutions)
endif()
include(cmake/ModuleRecipe.cmake)  # after framework/ and exercises/: it lists their sources
add_subdirectory(grader)
add_subdirectory(viewer)

if(SHADELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(SHADELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The default target builds what grading needs (the grader, the viewer, the
# modules, the exercises' unit-test programs): a student's edit of one
# exercise file compiles that file once and links its module. The test suites,
# the test modules (hostile, variants) and the benchmarks build with
# `cmake --build build --target shadelab_tests` (scripts/test does).
include(cmake/TestTargets.cmake)
shadelab_split_test_targets(shadelab_tests
  DIRECTORIES tests bench
  GRADING ex01_unit_tests ex02_unit_tests ex03_unit_tests ex04_unit_tests)

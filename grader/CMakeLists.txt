# shadelab::grader — discovery, comparison, workers, reports.
add_library(shadelab_grader STATIC
  src/catalogue.cpp
  src/compare.cpp
  src/worker.cpp
  src/sandbox.cpp
  src/isolation/jail.cpp
  src/grade.cpp
  src/report.cpp
  src/junit_report.cpp
  src/gradescope_report.cpp
  src/html_report.cpp
  src/sweep.cpp
  src/unit_tests.cpp
  src/process.cpp
  src/submission.cpp
  src/unpack.cpp
  src/printable.cpp
  src/gradebook.cpp
  src/submission_build.cpp
  src/batch.cpp
  src/kit.cpp
  src/refs.cpp
  src/terms.cpp
  src/mistakes.cpp)
add_library(shadelab::grader ALIAS shadelab_grader)
target_include_directories(shadelab_grader PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(shadelab_grader PUBLIC shadelab::framework PRIVATE shadelab::warnings)
target_link_libraries(shadelab_grader PRIVATE LibArchive::LibArchive)  # submissions as .zip/.tar(.gz)

# Batch grading compiles submissions the way CMake compiles the exercises
# module: the same compiler, the sources listed in exercises/CMakeLists.txt and
# the module entry points ('|' separates list items inside a definition).
set(_entry_names)
foreach(source IN LISTS SHADELAB_MODULE_ENTRY_SOURCES)
  get_filename_component(_name "${source}" NAME)
  list(APPEND _entry_names "${_name}")
endforeach()
string(REPLACE ";" "|" _entry_names "${_entry_names}")
string(REPLACE ";" "|" _exercise_sources "${SHADELAB_EXERCISE_SOURCES}")
target_compile_definitions(shadelab_grader PRIVATE
  SHADELAB_VERSION="${PROJECT_VERSION}"
  SHADELAB_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  SHADELAB_MODULE_FLAGS="-std=c++20 -O2 -DNDEBUG -fPIC -fvisibility=hidden -Wall -Wextra"
  SHADELAB_MODULE_ENTRY="${_entry_names}"
  SHADELAB_EXERCISE_SOURCES="${_exercise_sources}")

# The CLI lives at build/shadelab; it finds modules in build/modules/.
add_executable(shadelab src/main.cpp)
target_link_libraries(shadelab PRIVATE shadelab::grader CLI11::CLI11 shadelab::warnings)
target_compile_definitions(shadelab PRIVATE SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}")
set_target_properties(shadelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# The unit-test server: loads a submission's module inside the sandbox and
# answers the trusted unit-test programs' calls (grader/src/isolation/).
add_executable(shadelab_unit_server src/isolation/unit_server_main.cpp)
target_link_libraries(shadelab_unit_server PRIVATE shadelab::framework shadelab::warnings)
set_target_properties(shadelab_unit_server PROPERTIES
  OUTPUT_NAME shadelab-unit-server RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(shadelab shadelab_unit_server)

# The implementation modules must exist before the CLI is useful.
add_dependencies(shadelab shadelab_exercises)
if(TARGET shadelab_solutions)
  add_dependencies(shadelab shadelab_solutions shadelab_solutions_traced)
endif()

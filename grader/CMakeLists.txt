# shadelab::grader — discovery, comparison, workers, reports.
add_library(shadelab_grader STATIC
  # references/: which scenes exist, their reference images, the mistake catalogue
  src/references/catalogue.cpp
  src/references/refs.cpp
  src/references/mistakes.cpp
  src/references/lookalikes.cpp
  src/references/envelope.cpp
  src/references/reference_timings.cpp
  # compare/: scoring one image against its reference (and perceptually), per-term variants
  src/compare/compare.cpp
  src/compare/colour_difference.cpp
  src/compare/perceptual_compare.cpp
  src/compare/terms.cpp
  # sweep/: error against render time over the parameters that trade one for the other
  src/sweep/parameters.cpp
  src/sweep/sweep.cpp
  src/sweep/sweep_output.cpp
  src/sweep/sweep_page.cpp
  # isolation/: running student code (forked scene workers, bubblewrap, the jail)
  src/isolation/process.cpp
  src/isolation/jail.cpp
  src/isolation/result_codec.cpp
  src/isolation/render_caught.cpp
  src/isolation/fork_engine.cpp
  src/isolation/sandbox.cpp
  src/isolation/worker.cpp
  # grading/: one implementation's scenes and unit tests to a verdict
  src/grading/grade.cpp
  src/grading/localise.cpp
  src/grading/mistake_naming.cpp
  src/grading/tolerance.cpp
  src/grading/unit_tests.cpp
  src/grading/timing.cpp
  src/grading/look_hints.cpp
  # report/: the verdict as a table, results.json, JUnit, Gradescope, HTML
  src/report/report.cpp
  src/report/junit_report.cpp
  src/report/gradescope_report.cpp
  src/report/summary_report.cpp
  src/report/html_report.cpp
  src/report/chart_library.cpp
  # batch/: a class of submissions: unpack, build, grade, gradebook
  src/batch/submission.cpp
  src/batch/unpack.cpp
  src/batch/printable.cpp
  src/batch/gradebook.cpp
  src/batch/module_recipe.cpp
  src/batch/submission_build.cpp
  src/batch/batch.cpp
  # cli/: the student kit (main.cpp, the CLI itself, is the executable below)
  src/cli/kit.cpp
  src/cli/classroom.cpp
  src/cli/gradescope_export.cpp)
add_library(shadelab::grader ALIAS shadelab_grader)
target_include_directories(shadelab_grader PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")  # internals as "isolation/jail.h"
target_link_libraries(shadelab_grader PUBLIC shadelab::framework PRIVATE shadelab::warnings)
target_link_libraries(shadelab_grader PRIVATE LibArchive::LibArchive)  # submissions as .zip/.tar(.gz)
# Batch grading compiles submissions with the build's own module recipe.
target_link_libraries(shadelab_grader PRIVATE shadelab::module_recipe)
target_compile_definitions(shadelab_grader PRIVATE SHADELAB_VERSION="${PROJECT_VERSION}")

# The CLI lives at build/shadelab-cli, started by build/shadelab (a launcher
# that links nothing: src/cli/launcher.cpp); it finds modules in build/modules/.
add_executable(shadelab src/cli/main.cpp)
target_link_libraries(shadelab PRIVATE shadelab::grader CLI11::CLI11 shadelab::warnings)
target_compile_definitions(shadelab PRIVATE SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}")
set_target_properties(shadelab PROPERTIES OUTPUT_NAME shadelab-cli RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_executable(shadelab_launcher src/cli/launcher.cpp "${PROJECT_SOURCE_DIR}/framework/src/huge_pages.cpp")
target_include_directories(shadelab_launcher PRIVATE "${PROJECT_SOURCE_DIR}/framework/include")
target_link_libraries(shadelab_launcher PRIVATE shadelab::warnings)
set_target_properties(shadelab_launcher PROPERTIES OUTPUT_NAME shadelab RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(shadelab shadelab_launcher)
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
foreach(_variant shadelab_solutions_fma shadelab_solutions_x87)  # the envelopes' code variants
  if(TARGET ${_variant})
    add_dependencies(shadelab ${_variant})
  endif()
endforeach()

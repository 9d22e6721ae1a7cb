# shadelab::grader — discovery, comparison, workers, reports.
add_library(shadelab_grader STATIC
  src/catalogue.cpp
  src/compare.cpp
  src/worker.cpp
  src/grade.cpp
  src/report.cpp
  src/refs.cpp)
add_library(shadelab::grader ALIAS shadelab_grader)
target_include_directories(shadelab_grader PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(shadelab_grader PUBLIC shadelab::framework PRIVATE shadelab::warnings)

# The CLI lives at build/shadelab; it finds modules in build/modules/.
add_executable(shadelab src/main.cpp)
target_link_libraries(shadelab PRIVATE shadelab::grader CLI11::CLI11 shadelab::warnings)
target_compile_definitions(shadelab PRIVATE SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}")
set_target_properties(shadelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# The implementation modules must exist before the CLI is useful.
add_dependencies(shadelab shadelab_exercises)
if(TARGET shadelab_solutions)
  add_dependencies(shadelab shadelab_solutions)
endif()

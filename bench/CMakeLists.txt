# Google Benchmark programs; bench/run runs them all and prints the ratios.
find_package(benchmark CONFIG QUIET)
shadelab_require_package(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")

function(shadelab_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shadelab::grader benchmark::benchmark shadelab::warnings)
  target_compile_definitions(${name} PRIVATE
    SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}" SHADELAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endfunction()

shadelab_add_benchmark(render_bench render_bench.cpp)
shadelab_add_benchmark(compare_bench compare_bench.cpp)

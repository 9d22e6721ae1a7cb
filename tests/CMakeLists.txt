include(GoogleTest)

# shadelab_add_test(NAME SOURCES... [LABELS l...]) — one GoogleTest binary,
# each case registered with ctest (with a timeout) under the given labels.
function(shadelab_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS;LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main shadelab::warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}"
    SHADELAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name}
    PROPERTIES TIMEOUT 120 LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

shadelab_add_test(framework_tests
  framework/meshes_test.cpp
  framework/scene_test.cpp
  LABELS framework
  LIBS shadelab::framework tinyobjloader::tinyobjloader)

shadelab_add_test(image_tests
  framework/image_test.cpp
  LABELS framework
  LIBS shadelab::framework)

# Loads the real modules and GL: needs both built first.
shadelab_add_test(implementation_tests
  framework/implementation_test.cpp
  LABELS framework
  LIBS shadelab::framework)
add_dependencies(implementation_tests shadelab_exercises)

# Exercise unit tests: run against the module named by SHADELAB_IMPL (a path),
# by default the solutions (or, in a student kit, the exercises).
if(TARGET shadelab_solutions)
  set(SHADELAB_UNIT_IMPL "${CMAKE_BINARY_DIR}/modules/shadelab_solutions.so")
else()
  set(SHADELAB_UNIT_IMPL "${CMAKE_BINARY_DIR}/modules/shadelab_exercises.so")
endif()
# shadelab_add_unit_test(NAME SOURCE): one exercise's unit tests, loading the
# module at SHADELAB_UNIT_IMPL (overridable at run time with SHADELAB_IMPL).
function(shadelab_add_unit_test name source)
  shadelab_add_test(${name} ${source} LABELS unit LIBS shadelab::framework)
  target_compile_definitions(${name} PRIVATE SHADELAB_UNIT_IMPL="${SHADELAB_UNIT_IMPL}")
  add_dependencies(${name} shadelab_exercises)
  if(TARGET shadelab_solutions)
    add_dependencies(${name} shadelab_solutions)
  endif()
endfunction()

shadelab_add_unit_test(ex01_unit_tests exercises/ex01_color_test.cpp)
shadelab_add_unit_test(ex02_unit_tests exercises/ex02_lighting_test.cpp)
shadelab_add_unit_test(ex03_unit_tests exercises/ex03_texture_test.cpp)
if(TARGET shadelab_solutions)
  add_dependencies(implementation_tests shadelab_solutions)
endif()

# A hostile implementation for the end-to-end tests (segfault, hang, abort, exit).
# Only exercise 01 misbehaves; exercises 02 and 03 are the untouched stubs.
shadelab_add_implementation(hostile_color modules/hostile_color.cpp
  "${PROJECT_SOURCE_DIR}/exercises/02_lighting/lighting.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp")

# The CLI end to end: run serially, each case renders every scene.
shadelab_add_test(cli_tests
  e2e/cli_test.cpp
  LABELS e2e
  LIBS shadelab::framework)
add_dependencies(cli_tests shadelab hostile_color)

if(TARGET shadelab_solutions)
  shadelab_add_test(mistakes_tests
    e2e/mistakes_test.cpp
    LABELS e2e
    LIBS shadelab::framework)
  add_dependencies(mistakes_tests shadelab
    shadelab_mistake_NoNlGate shadelab_mistake_ReflectSignFlipped shadelab_mistake_NormalMatrixNotInverse)
  add_dependencies(mistakes_tests shadelab_mistakes)  # every module solutions/mistakes.json names
endif()

shadelab_add_test(oracle_tests
  oracle/ex01_oracle_test.cpp
  oracle/ex02_oracle_test.cpp
  oracle/ex03_oracle_test.cpp
  LABELS oracle
  LIBS shadelab::framework)
add_dependencies(oracle_tests shadelab_exercises)
if(TARGET shadelab_solutions)
  add_dependencies(oracle_tests shadelab_solutions)
endif()

# The EGL-surfaceless backend (for Mesa >= 25.1, which has no OSMesa) must
# reproduce the same references: every public scene graded through it.
if(TARGET shadelab_solutions)
  add_test(NAME egl.grade_solutions COMMAND shadelab grade --impl solutions --held-out)
  set_tests_properties(egl.grade_solutions PROPERTIES
    ENVIRONMENT "SHADELAB_GL=egl" LABELS "e2e;egl" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\(egl, GL [0-9]")
endif()
add_test(NAME gl_backend.unknown_is_a_usage_error COMMAND shadelab render 01_color/parallelogram -o /tmp/x.png)
set_tests_properties(gl_backend.unknown_is_a_usage_error PROPERTIES
  ENVIRONMENT "SHADELAB_GL=vulkan" LABELS e2e TIMEOUT 60
  PASS_REGULAR_EXPRESSION "SHADELAB_GL=vulkan is not a GL backend; use osmesa or egl")

# The grader's comparison model and reports, in process.
shadelab_add_test(grader_tests
  grader/compare_test.cpp
  LABELS grader
  LIBS shadelab::grader)
add_subdirectory(viewer)

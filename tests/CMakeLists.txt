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

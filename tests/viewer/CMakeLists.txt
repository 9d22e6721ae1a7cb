# The viewer (docs/viewer.md): ctest -L viewer.
# Window-free parts: settings, the scene writer, camera, heatmap, the module
# builder, the state model and the scripted mode.
shadelab_add_test(viewer_core_tests viewer_core_test.cpp viewer_state_test.cpp look_source_test.cpp
  LABELS viewer
  LIBS shadelab::viewer_core)
add_dependencies(viewer_core_tests shadelab_exercises shadelab)  # shadelab: the report the viewer is checked against

# The window under Xvfb: screenshots against `shadelab render`, edits, build errors.
# Each case starts its own Xvfb and compiles or renders, so the timeout is longer.
add_executable(viewer_tests viewer_test.cpp)
target_link_libraries(viewer_tests PRIVATE GTest::gtest_main shadelab::framework nlohmann_json::nlohmann_json
  shadelab::warnings)
target_compile_definitions(viewer_tests PRIVATE
  SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}" SHADELAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(viewer_tests PROPERTIES TIMEOUT 400 LABELS viewer DISCOVERY_TIMEOUT 60)
add_dependencies(viewer_tests shadelab-view shadelab)

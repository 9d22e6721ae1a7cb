# shadelab-view: the interactive viewer (docs/viewer.md). It renders through the
# grader's headless path (shadelab::renderScene) and only displays the result in a
# GLFW window; every GL call of its own goes through pointers from
# glfwGetProcAddress (docs/architecture.md §6).

pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
shadelab_require_package(IMGUI_FOUND "Dear ImGui (pkg-config imgui)" "libimgui-dev")

# What does not need a window: scene edits and the JSON writer, the camera
# controls, the difference views, the source watcher and module builder, the
# state model (what is shown and why) and the scripted mode.
add_library(shadelab_viewer_core STATIC
  src/scene_edit.cpp
  src/look_source.cpp
  src/view_images.cpp
  src/module_builder.cpp
  src/viewer_state.cpp
  src/scripted.cpp)
add_library(shadelab::viewer_core ALIAS shadelab_viewer_core)
target_include_directories(shadelab_viewer_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(shadelab_viewer_core
  PUBLIC shadelab::grader nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE shadelab::warnings)

# Where this build is, for the viewer's rebuild of a student's exercises/
# outside this source tree (e.g. --root /tmp/copy); the compiler and flags are
# the build's module recipe (cmake/ModuleRecipe.cmake, through the grader).
configure_file(src/build_config.h.in "${CMAKE_CURRENT_BINARY_DIR}/build_config.h.in" @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/shadelab_view_build_config.h"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/build_config.h.in")
target_include_directories(shadelab_viewer_core PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")

add_executable(shadelab-view
  src/main.cpp
  src/viewer.cpp
  src/panel.cpp
  src/image_area.cpp
  src/window_gl.cpp
  src/imgui_renderer.cpp)
target_link_libraries(shadelab-view PRIVATE
  shadelab::viewer_core glfw PkgConfig::IMGUI CLI11::CLI11 shadelab::warnings)
target_compile_definitions(shadelab-view PRIVATE SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}")
set_target_properties(shadelab-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(shadelab-view shadelab_exercises)
if(TARGET shadelab_solutions)
  add_dependencies(shadelab-view shadelab_solutions)
endif()

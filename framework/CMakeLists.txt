# shadelab::api — the headers implementation modules compile against (header-only).
add_library(shadelab_api INTERFACE)
add_library(shadelab::api ALIAS shadelab_api)
target_include_directories(shadelab_api INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/include" "${SHADELAB_GL_INCLUDE_DIR}")
target_link_libraries(shadelab_api INTERFACE glm::glm)

# Compiled into every implementation module (see cmake/ImplementationModule.cmake).
set(SHADELAB_MODULE_ENTRY_SOURCES
  "${CMAKE_CURRENT_SOURCE_DIR}/module/abi_entry.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/module/tables_entry.cpp"
  CACHE INTERNAL "Sources every implementation module includes")

# shadelab::framework — scenes, meshes, images, GL contexts, pipelines.
add_library(shadelab_framework STATIC
  src/gl_api.cpp
  src/gl_library.cpp
  src/gl_context.cpp
  src/gl_context_osmesa.cpp
  src/gl_context_egl.cpp
  src/framebuffer.cpp
  src/gbuffer.cpp
  src/pipeline_gl.cpp
  src/pipeline_phong.cpp
  src/point_line_raster.cpp
  src/pipeline_gouraud.cpp
  src/mesh_submit.cpp
  src/lighting_setup.cpp
  src/framework_lighting.cpp
  src/texture_setup.cpp
  src/render.cpp
  src/implementation.cpp
  src/call_recorder.cpp
  src/substitution.cpp
  src/remote/framing.cpp
  src/remote/channel.cpp
  src/remote/client.cpp
  src/remote/server.cpp
  src/image.cpp
  src/texture_images.cpp
  src/atomic_file.cpp
  src/huge_pages.cpp
  src/meshes.cpp
  src/obj_loader.cpp
  src/obj_check.cpp
  src/bounded_file.cpp
  src/json_locator.cpp
  src/json_reader.cpp
  src/scene_reader.cpp
  src/scene_objects.cpp
  src/scene_primitives.cpp
  src/scene_lights.cpp
  src/scene_textures.cpp
  src/scene_writer.cpp)
add_library(shadelab::framework ALIAS shadelab_framework)
target_include_directories(shadelab_framework PRIVATE src
  "${SHADELAB_OSMESA_INCLUDE_DIR}" "${SHADELAB_EGL_INCLUDE_DIR}")
target_link_libraries(shadelab_framework
  PUBLIC shadelab::api OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader shadelab::warnings ${CMAKE_DL_LIBS} Threads::Threads)

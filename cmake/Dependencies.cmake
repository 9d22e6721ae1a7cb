# Every dependency comes from a Debian 12 package; a missing one stops the
# configure step with the package to install (scripts/setup installs them all).

function(shadelab_require_package found_var what debian_package)
  if(NOT ${found_var})
    message(FATAL_ERROR
      "shadelab: ${what} was not found.\n"
      "Install it with:  sudo apt-get install ${debian_package}\n"
      "(or run scripts/setup, which installs every package in scripts/packages.txt)")
  endif()
endfunction()

find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
shadelab_require_package(PkgConfig_FOUND "pkg-config" "pkg-config")

find_package(glm CONFIG QUIET)
shadelab_require_package(glm_FOUND "GLM" "libglm-dev")

find_package(nlohmann_json 3.10 CONFIG QUIET)
shadelab_require_package(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")

find_package(CLI11 CONFIG QUIET)
shadelab_require_package(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(tinyobjloader CONFIG QUIET)
shadelab_require_package(tinyobjloader_FOUND "tinyobjloader" "libtinyobjloader-dev")

# Submissions as .zip, .tar, .tar.gz: read entry by entry (grader/src/batch/unpack.cpp).
find_package(LibArchive QUIET)
shadelab_require_package(LibArchive_FOUND "libarchive" "libarchive-dev")

find_package(OpenImageIO CONFIG QUIET)
shadelab_require_package(OpenImageIO_FOUND "OpenImageIO" "libopenimageio-dev")
# Debian 12's OpenImageIO config lists /usr/include/opencv4 (an optional
# dependency, libopencv-dev) as an include folder; CMake refuses missing ones.
# OIIO's own headers do not need it, so drop folders that do not exist.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")

find_package(glfw3 3.3 CONFIG QUIET)
shadelab_require_package(glfw3_FOUND "GLFW 3.3" "libglfw3-dev")

# GL headers only: the GL libraries themselves are loaded at run time by the
# chosen context backend (OSMesa or EGL), never linked (docs/architecture.md §2).
find_path(SHADELAB_GL_INCLUDE_DIR GL/gl.h)
shadelab_require_package(SHADELAB_GL_INCLUDE_DIR "OpenGL headers (GL/gl.h)" "libgl-dev")
find_path(SHADELAB_OSMESA_INCLUDE_DIR GL/osmesa.h)
shadelab_require_package(SHADELAB_OSMESA_INCLUDE_DIR "OSMesa headers (GL/osmesa.h)" "libosmesa6-dev")
find_path(SHADELAB_EGL_INCLUDE_DIR EGL/egl.h)
shadelab_require_package(SHADELAB_EGL_INCLUDE_DIR "EGL headers (EGL/egl.h)" "libegl-dev")

if(SHADELAB_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  shadelab_require_package(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
endif()

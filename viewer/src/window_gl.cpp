#include "window_gl.h"

#include <stdexcept>
#include <string>

namespace shadelab::viewer {

void WindowGl::load(void* (*lookup)(const char*)) {
#define SHADELAB_WINDOW_GL_LOAD(name)                                                                  \
  name = reinterpret_cast<decltype(name)>(lookup(#name));                                              \
  if (name == nullptr)                                                                                  \
    throw std::runtime_error(std::string("the window's GL context has no ") + #name +                  \
                             " (glfwGetProcAddress returned null)");
  SHADELAB_WINDOW_GL_FUNCTIONS(SHADELAB_WINDOW_GL_LOAD)
#undef SHADELAB_WINDOW_GL_LOAD
}

void WindowTexture::upload(const WindowGl& gl, int width, int height, const unsigned char* rgba) {
  if (id_ == 0) {
    GLuint id = 0;
    gl.glGenTextures(1, &id);
    id_ = id;
  }
  gl.glBindTexture(GL_TEXTURE_2D, id_);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (width == width_ && height == height_) {
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  } else {
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    width_ = width;
    height_ = height;
  }
  gl.glBindTexture(GL_TEXTURE_2D, 0);
}

void WindowTexture::destroy(const WindowGl& gl) {
  if (id_ != 0) {
    GLuint id = id_;
    gl.glDeleteTextures(1, &id);
  }
  id_ = 0;
  width_ = height_ = 0;
}

}  // namespace shadelab::viewer

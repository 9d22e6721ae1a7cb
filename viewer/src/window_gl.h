// The GL entry points the viewer's window uses, as pointers from
// glfwGetProcAddress. Never call plain gl* in the viewer: libOSMesa is loaded
// with RTLD_GLOBAL for the headless renderer, and plain gl* would bind to it
// instead of the window's context (docs/architecture.md §2, §6). The viewer tests check
// that the executable has no undefined gl* symbol.
#pragma once

// Prototypes only for decltype (never called directly); the same macro as
// shadelab/gl_api.h, so either header may come first.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

namespace shadelab::viewer {

#define SHADELAB_WINDOW_GL_FUNCTIONS(X)                                                                \
  X(glGetError) X(glGetString) X(glGetIntegerv) X(glViewport) X(glClearColor) X(glClear) X(glEnable)  \
  X(glDisable) X(glBlendFunc) X(glScissor) X(glMatrixMode) X(glLoadIdentity) X(glOrtho)               \
  X(glPushMatrix) X(glPopMatrix) X(glPushAttrib) X(glPopAttrib) X(glEnableClientState)                \
  X(glDisableClientState) X(glVertexPointer) X(glTexCoordPointer) X(glColorPointer) X(glDrawElements) \
  X(glPolygonMode) X(glShadeModel) X(glTexEnvi) X(glGenTextures) X(glDeleteTextures) X(glBindTexture) \
  X(glTexParameteri) X(glTexImage2D) X(glTexSubImage2D) X(glPixelStorei) X(glReadPixels)              \
  X(glReadBuffer) X(glFinish)

struct WindowGl {
#define SHADELAB_WINDOW_GL_MEMBER(name) decltype(&::name) name = nullptr;
  SHADELAB_WINDOW_GL_FUNCTIONS(SHADELAB_WINDOW_GL_MEMBER)
#undef SHADELAB_WINDOW_GL_MEMBER

  // Fills every pointer through `lookup` (glfwGetProcAddress, with the window's
  // context current); throws std::runtime_error naming a missing one.
  void load(void* (*lookup)(const char*));
};

// An RGBA8 texture in the window's context, nearest-filtered (pixels stay exact
// at integer zoom).
class WindowTexture {
 public:
  WindowTexture() = default;
  void upload(const WindowGl& gl, int width, int height, const unsigned char* rgba);
  void destroy(const WindowGl& gl);
  unsigned id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return id_ == 0 || width_ == 0; }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace shadelab::viewer

// Framework internals: students need not read this.
// The GL entry points the framework itself calls, as function pointers fetched
// from the loaded GL library. The framework never calls plain gl* symbols: they
// would bind to whichever GL library the dynamic linker saw first
// (docs/architecture.md §2, §6). Students' modules do call plain gl*; those
// bind to the library the context backend loaded with RTLD_GLOBAL.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <functional>

namespace shadelab {

// X(name): every function the framework uses. Add a name here to use it.
#define SHADELAB_GL_FUNCTIONS(X)                                                          \
  X(glGetError) X(glGetString) X(glGetIntegerv) X(glFinish) X(glViewport) X(glClearColor) \
  X(glClear) X(glEnable) X(glDisable) X(glDepthFunc) X(glCullFace) X(glMatrixMode) X(glLoadIdentity)    \
  X(glLoadMatrixf) X(glShadeModel) X(glColor4f) X(glColor4fv) X(glNormal3fv)             \
  X(glTexCoord2fv) X(glTexCoord3f) X(glTexEnvi) X(glVertex3fv) X(glVertex2f) X(glBegin) X(glEnd) X(glPixelStorei) X(glReadPixels)    \
  X(glReadBuffer) X(glDrawBuffers) X(glPushAttrib) X(glPopAttrib)                         \
  X(glGenFramebuffers) X(glBindFramebuffer) X(glDeleteFramebuffers)                       \
  X(glGenRenderbuffers) X(glBindRenderbuffer) X(glDeleteRenderbuffers)                    \
  X(glRenderbufferStorage) X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus)       \
  X(glCreateShader) X(glShaderSource) X(glCompileShader) X(glGetShaderiv)                 \
  X(glGetShaderInfoLog) X(glDeleteShader) X(glCreateProgram) X(glAttachShader)            \
  X(glBindAttribLocation) X(glBindFragDataLocation) X(glLinkProgram) X(glGetProgramiv)    \
  X(glGetProgramInfoLog) X(glUseProgram) X(glDeleteProgram) X(glGetUniformLocation)       \
  X(glUniformMatrix4fv) X(glUniform1f) X(glGenBuffers) X(glBindBuffer) X(glBufferData)                   \
  X(glDeleteBuffers) X(glGenVertexArrays) X(glBindVertexArray) X(glDeleteVertexArrays)    \
  X(glVertexAttribPointer) X(glEnableVertexAttribArray) X(glDrawArrays)                 \
  X(glGenTextures) X(glBindTexture) X(glTexParameteri) X(glTexParameterfv) X(glTexImage2D)                 \
  X(glLightfv) X(glLightf) X(glLightModelfv) X(glLightModeli) X(glMaterialfv) X(glMaterialf)   \
  X(glPointSize) X(glLineWidth) X(glPolygonMode)

struct GlApi {
#define SHADELAB_GL_MEMBER(name) decltype(&::name) name = nullptr;
  SHADELAB_GL_FUNCTIONS(SHADELAB_GL_MEMBER)
#undef SHADELAB_GL_MEMBER

  // Fills every pointer through `lookup`; throws naming the first missing one.
  void load(const std::function<void*(const char*)>& lookup);
};

}  // namespace shadelab

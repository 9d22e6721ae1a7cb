// Framework internals: students need not read this.
// An off-screen framebuffer with N color targets of one format and a depth buffer.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <vector>

namespace shadelab::detail {

class Framebuffer {
 public:
  Framebuffer(const GlApi& gl, int width, int height, GLenum color_format, int color_targets);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Reads 8-bit target `index` as RGBA floats k/255, row 0 at the top.
  Image read(int index) const;
  // Float targets: RGBA floats straight into `out` (width * height * 4), in
  // GL's row order (row 0 at the bottom).
  void readFloats(int index, float* out) const;

 private:
  const GlApi& gl_;
  int width_, height_;
  GLenum format_;
  GLuint fbo_ = 0, depth_ = 0;
  std::vector<GLuint> colors_;
};

// What both fixed-function pipelines do first: clear to the scene's background,
// depth test (LEQUAL, as the G-buffer), the scene's projection, then the
// modelview stack selected for the caller.
void beginFrame(const GlApi& gl, const Scene& scene);

// Throws GlError if the context has an error flag set, naming `where`.
void checkGl(const GlApi& gl, const char* where);
// Drains the error flags into readable names (GL_INVALID_ENUM, ...).
std::vector<std::string> drainGlErrors(const GlApi& gl);

}  // namespace shadelab::detail

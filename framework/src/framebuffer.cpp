// Framework internals: students need not read this.
#include "framebuffer.h"

#include "shadelab/gl_context.h"

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace shadelab::detail {

namespace {
std::string glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error " + std::to_string(error);
  }
}
}  // namespace

std::vector<std::string> drainGlErrors(const GlApi& gl) {
  std::vector<std::string> errors;
  for (GLenum e = gl.glGetError(); e != GL_NO_ERROR && errors.size() < 16; e = gl.glGetError())
    errors.push_back(glErrorName(e));
  return errors;
}

void checkGl(const GlApi& gl, const char* where) {
  auto errors = drainGlErrors(gl);
  if (!errors.empty()) throw GlError(std::string(where) + ": " + errors.front());
}

void beginFrame(const GlApi& gl, const Scene& scene) {
  const Color4 bg = scene.background;
  gl.glClearColor(bg.r, bg.g, bg.b, bg.a);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LEQUAL);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix()));
  gl.glMatrixMode(GL_MODELVIEW);
}

Framebuffer::Framebuffer(const GlApi& gl, int width, int height, GLenum color_format, int color_targets)
    : gl_(gl), width_(width), height_(height), format_(color_format), colors_(color_targets) {
  gl_.glGenFramebuffers(1, &fbo_);
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.glGenRenderbuffers(color_targets, colors_.data());
  std::vector<GLenum> draw_buffers;
  for (int i = 0; i < color_targets; ++i) {
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, colors_[i]);
    gl_.glRenderbufferStorage(GL_RENDERBUFFER, color_format, width, height);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER, colors_[i]);
    draw_buffers.push_back(GL_COLOR_ATTACHMENT0 + i);
  }
  gl_.glGenRenderbuffers(1, &depth_);
  gl_.glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  gl_.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  gl_.glDrawBuffers(color_targets, draw_buffers.data());
  const GLenum status = gl_.glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("off-screen framebuffer incomplete (status 0x" + std::to_string(status) + ")");
  gl_.glViewport(0, 0, width, height);
  checkGl(gl_, "creating the off-screen framebuffer");
}

Framebuffer::~Framebuffer() {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.glDeleteRenderbuffers(static_cast<GLsizei>(colors_.size()), colors_.data());
  gl_.glDeleteRenderbuffers(1, &depth_);
  gl_.glDeleteFramebuffers(1, &fbo_);
}

void Framebuffer::readFloats(int index, float* out) const {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.glReadBuffer(GL_COLOR_ATTACHMENT0 + index);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, out);
  checkGl(gl_, "reading the G-buffer back");
}

Image Framebuffer::read(int index) const {
  if (format_ != GL_RGBA8) throw GlError("Framebuffer::read is for 8-bit targets; use readFloats");
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.glReadBuffer(GL_COLOR_ATTACHMENT0 + index);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image(width_, height_);
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<unsigned char> bytes(row * height_);
  gl_.glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  for (int y = 0; y < height_; ++y)  // GL's row 0 is the bottom
    for (std::size_t i = 0; i < row; ++i) image.pixels[y * row + i] = bytes[(height_ - 1 - y) * row + i] / 255.0f;
  checkGl(gl_, "reading the framebuffer back");
  return image;
}

}  // namespace shadelab::detail

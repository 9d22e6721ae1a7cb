// Framework internals: students need not read this.
#include "shadelab/gl_api.h"

#include <stdexcept>
#include <string>

namespace shadelab {

void GlApi::load(const std::function<void*(const char*)>& lookup) {
#define SHADELAB_GL_LOAD(name)                                                                      \
  name = reinterpret_cast<decltype(name)>(lookup(#name));                                           \
  if (name == nullptr)                                                                              \
    throw std::runtime_error("the GL library does not provide " #name                               \
                             "; shadelab needs OpenGL 3.3 compatibility (Mesa's llvmpipe has 4.5)");
  SHADELAB_GL_FUNCTIONS(SHADELAB_GL_LOAD)
#undef SHADELAB_GL_LOAD
}

}  // namespace shadelab

// Framework internals: students need not read this.
#include "shadelab/gl_context.h"

#include <cstdlib>
#include <string>

namespace shadelab {

std::unique_ptr<GlContext> createOSMesaContext();  // gl_context_osmesa.cpp
std::unique_ptr<GlContext> createEglContext();     // gl_context_egl.cpp
void preloadOSMesa();                              // gl_context_osmesa.cpp
void preloadEgl();                                 // gl_context_egl.cpp

const char* toString(GlBackend backend) { return backend == GlBackend::OSMesa ? "osmesa" : "egl"; }

GlBackend requestedGlBackend() {
  const char* value = std::getenv("SHADELAB_GL");
  if (value == nullptr || *value == '\0' || std::string(value) == "osmesa") return GlBackend::OSMesa;
  if (std::string(value) == "egl") return GlBackend::Egl;
  throw GlError(std::string("SHADELAB_GL=") + value + " is not a GL backend; use osmesa or egl");
}

std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend) {
  return backend == GlBackend::OSMesa ? createOSMesaContext() : createEglContext();
}

void preloadGlLibrary(GlBackend backend) { backend == GlBackend::OSMesa ? preloadOSMesa() : preloadEgl(); }

}  // namespace shadelab

// Framework internals: students need not read this.
// A headless GL context behind one interface, with two backends:
//   osmesa - Mesa's off-screen library (Mesa <= 25.0)
//   egl    - EGL on the surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA)
// Chosen with SHADELAB_GL=osmesa|egl (default: osmesa, falling back to egl when
// libOSMesa is missing). One process uses one backend: both libraries export gl*
// symbols and a module's calls bind to the first one loaded
// (docs/architecture.md §1, §2).
#pragma once

#include "shadelab/gl_api.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace shadelab {

enum class GlBackend { OSMesa, Egl };

struct GlInfo {
  std::string backend;   // "osmesa" or "egl"
  std::string version;   // GL_VERSION
  std::string renderer;  // GL_RENDERER
  std::string vendor;    // GL_VENDOR
};

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread.
  virtual void makeCurrent() = 0;
  // Releases it (required before another context, e.g. a window's, is made current).
  virtual void release() = 0;

  const GlApi& gl() const { return gl_; }
  const GlInfo& info() const { return info_; }

 protected:
  GlApi gl_;
  GlInfo info_;
};

// The backend SHADELAB_GL asks for (throws GlError on an unknown value).
GlBackend requestedGlBackend();
const char* toString(GlBackend backend);

// A new compatibility-profile context, already current. Throws GlError with
// what to install or set when the backend cannot start.
std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend = requestedGlBackend());

}  // namespace shadelab

namespace shadelab {
// Loads the backend's GL library (RTLD_GLOBAL) without creating a context; an
// implementation module can only be loaded after this (its gl* must bind).
void preloadGlLibrary(GlBackend backend = requestedGlBackend());
}  // namespace shadelab

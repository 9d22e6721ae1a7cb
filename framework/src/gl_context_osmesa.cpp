// Framework internals: students need not read this.
// OSMesa backend. The framebuffer the grader reads is an FBO the renderer
// creates, so OSMesa's own buffer is a single pixel.
#include "gl_library.h"
#include "shadelab/gl_context.h"

#include <GL/osmesa.h>

#include <array>

namespace shadelab {
namespace {

struct OSMesaApi {
  decltype(&::OSMesaCreateContextExt) createContextExt;
  decltype(&::OSMesaMakeCurrent) makeCurrent;
  decltype(&::OSMesaDestroyContext) destroyContext;
  decltype(&::OSMesaGetProcAddress) getProcAddress;
};

const OSMesaApi& osmesa() {
  static const OSMesaApi api = [] {
    void* lib = detail::loadGlLibrary(GlBackend::OSMesa, {"libOSMesa.so.8", "libOSMesa.so"},
                                      "libosmesa6");
    return OSMesaApi{
        reinterpret_cast<decltype(&::OSMesaCreateContextExt)>(detail::requireSymbol(lib, "OSMesaCreateContextExt")),
        reinterpret_cast<decltype(&::OSMesaMakeCurrent)>(detail::requireSymbol(lib, "OSMesaMakeCurrent")),
        reinterpret_cast<decltype(&::OSMesaDestroyContext)>(detail::requireSymbol(lib, "OSMesaDestroyContext")),
        reinterpret_cast<decltype(&::OSMesaGetProcAddress)>(detail::requireSymbol(lib, "OSMesaGetProcAddress")),
    };
  }();
  return api;
}

class OSMesaBackendContext final : public GlContext {
 public:
  OSMesaBackendContext() {
    context_ = osmesa().createContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw GlError("OSMesaCreateContextExt failed");
    makeCurrent();
    gl_.load([](const char* name) { return reinterpret_cast<void*>(osmesa().getProcAddress(name)); });
    info_ = {"osmesa", reinterpret_cast<const char*>(gl_.glGetString(GL_VERSION)),
             reinterpret_cast<const char*>(gl_.glGetString(GL_RENDERER)),
             reinterpret_cast<const char*>(gl_.glGetString(GL_VENDOR))};
  }
  ~OSMesaBackendContext() override {
    release();
    osmesa().destroyContext(context_);
  }
  OSMesaBackendContext(const OSMesaBackendContext&) = delete;
  OSMesaBackendContext& operator=(const OSMesaBackendContext&) = delete;

  void makeCurrent() override {
    if (!osmesa().makeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw GlError("OSMesaMakeCurrent failed");
  }
  void release() override { osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0); }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<GlContext> createOSMesaContext() { return std::make_unique<OSMesaBackendContext>(); }

void preloadOSMesa() { osmesa(); }

}  // namespace shadelab

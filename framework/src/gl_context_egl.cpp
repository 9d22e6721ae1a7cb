// Framework internals: students need not read this.
// EGL backend on Mesa's surfaceless platform: no window system, no surface; the
// renderer draws into its own FBO. gl* entry points come from glvnd's libOpenGL.
#include "gl_library.h"
#include "shadelab/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstdio>
#include <string>

namespace shadelab {
namespace {

struct EglApi {
  void* gl_library = nullptr;
  decltype(&::eglGetProcAddress) getProcAddress;
  decltype(&::eglInitialize) initialize;
  decltype(&::eglBindAPI) bindApi;
  decltype(&::eglCreateContext) createContext;
  decltype(&::eglMakeCurrent) makeCurrent;
  decltype(&::eglDestroyContext) destroyContext;
  decltype(&::eglGetError) getError;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay;
  EGLDisplay display = EGL_NO_DISPLAY;
};

template <typename F>
F symbol(void* lib, const char* name) {
  return reinterpret_cast<F>(detail::requireSymbol(lib, name));
}

std::string eglErrorText(const EglApi& egl, const char* call) {
  return std::string(call) + " failed (EGL error 0x" + [&] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%04X", static_cast<unsigned>(egl.getError()));
    return std::string(hex);
  }() + ")";
}

const EglApi& egl() {
  static const EglApi api = [] {
    void* lib = detail::loadGlLibrary(GlBackend::Egl, {"libEGL.so.1"}, "libegl1 libegl-mesa0");
    EglApi a;
    a.gl_library = detail::loadGlLibrary(GlBackend::Egl, {"libOpenGL.so.0"}, "libopengl0");
    a.getProcAddress = symbol<decltype(&::eglGetProcAddress)>(lib, "eglGetProcAddress");
    a.initialize = symbol<decltype(&::eglInitialize)>(lib, "eglInitialize");
    a.bindApi = symbol<decltype(&::eglBindAPI)>(lib, "eglBindAPI");
    a.createContext = symbol<decltype(&::eglCreateContext)>(lib, "eglCreateContext");
    a.makeCurrent = symbol<decltype(&::eglMakeCurrent)>(lib, "eglMakeCurrent");
    a.destroyContext = symbol<decltype(&::eglDestroyContext)>(lib, "eglDestroyContext");
    a.getError = symbol<decltype(&::eglGetError)>(lib, "eglGetError");
    a.getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        a.getProcAddress("eglGetPlatformDisplayEXT"));
    if (a.getPlatformDisplay == nullptr)
      throw GlError("EGL has no eglGetPlatformDisplayEXT; the egl backend needs Mesa's EGL");
    a.display = a.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (a.display == EGL_NO_DISPLAY || !a.initialize(a.display, &major, &minor))
      throw GlError(eglErrorText(a, "eglInitialize on EGL_PLATFORM_SURFACELESS_MESA") +
                    "; install libegl-mesa0 and libgl1-mesa-dri");
    if (!a.bindApi(EGL_OPENGL_API)) throw GlError(eglErrorText(a, "eglBindAPI(EGL_OPENGL_API)"));
    return a;
  }();
  return api;
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    const EGLint attributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    context_ = egl().createContext(egl().display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) throw GlError(eglErrorText(egl(), "eglCreateContext"));
    makeCurrent();
    void* gl_library = egl().gl_library;
    gl_.load([gl_library](const char* name) {
      void* direct = dlsym(gl_library, name);
      return direct != nullptr ? direct : reinterpret_cast<void*>(egl().getProcAddress(name));
    });
    info_ = {"egl", reinterpret_cast<const char*>(gl_.glGetString(GL_VERSION)),
             reinterpret_cast<const char*>(gl_.glGetString(GL_RENDERER)),
             reinterpret_cast<const char*>(gl_.glGetString(GL_VENDOR))};
  }
  ~EglContext() override {
    release();
    egl().destroyContext(egl().display, context_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void makeCurrent() override {
    if (!egl().makeCurrent(egl().display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlError(eglErrorText(egl(), "eglMakeCurrent"));
  }
  void release() override {
    egl().makeCurrent(egl().display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

 private:
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContext>(); }

void preloadEgl() { egl(); }

}  // namespace shadelab

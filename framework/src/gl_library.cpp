// Framework internals: students need not read this.
#include "gl_library.h"

#include <dlfcn.h>

#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace shadelab::detail {

namespace {
std::mutex g_mutex;
std::optional<GlBackend> g_loaded_backend;
std::map<std::string, void*> g_handles;
}  // namespace

void* loadGlLibrary(GlBackend backend, const std::vector<const char*>& sonames,
                    const char* debian_package) {
  std::lock_guard lock(g_mutex);
  if (g_loaded_backend && *g_loaded_backend != backend)
    throw GlError(std::string("this process already uses the ") + toString(*g_loaded_backend) +
                  " GL backend; one process cannot use two (their gl* symbols collide). "
                  "Run a separate process with SHADELAB_GL=" + toString(backend));
  std::string tried;
  for (const char* soname : sonames) {
    if (auto it = g_handles.find(soname); it != g_handles.end()) return it->second;
    if (void* handle = dlopen(soname, RTLD_NOW | RTLD_GLOBAL)) {
      g_loaded_backend = backend;
      g_handles[soname] = handle;
      return handle;
    }
    tried += std::string(tried.empty() ? "" : ", ") + soname + " (" + dlerror() + ")";
  }
  throw GlError(std::string("cannot load the ") + toString(backend) + " GL library: tried " +
                tried + ". Install it with: sudo apt-get install " + debian_package);
}

void* requireSymbol(void* library, const char* name) {
  void* symbol = dlsym(library, name);
  if (symbol == nullptr) throw GlError(std::string("the GL library has no symbol ") + name);
  return symbol;
}

}  // namespace shadelab::detail

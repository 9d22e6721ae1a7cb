// Framework internals: students need not read this.
#include "shadelab/implementation.h"

#include "shadelab/gl_context.h"
#include "shadelab/module/abi.h"

#include <dlfcn.h>

namespace shadelab {

std::unique_ptr<Implementation> Implementation::load(const std::filesystem::path& module) {
  if (!std::filesystem::exists(module))
    throw ImplementationError(module.string() +
                              ": no such module. Build it first: cmake --build build");
  preloadGlLibrary();
  std::unique_ptr<Implementation> impl(new Implementation);
  impl->path_ = module;
  impl->handle_ = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (impl->handle_ == nullptr)
    throw ImplementationError(module.string() + ": cannot load module: " + dlerror());
  auto abi = reinterpret_cast<int (*)()>(dlsym(impl->handle_, "shadelab_module_abi"));
  if (abi == nullptr || abi() != SHADELAB_MODULE_ABI)
    throw ImplementationError(module.string() +
                              ": built against other shadelab headers; rebuild it (cmake --build build)");
#define SHADELAB_LOAD_TABLE(number, ns, Table, FUNCTIONS) impl->ns##_ = impl->table<Table>("shadelab_" #ns "_table");
  SHADELAB_EXERCISES(SHADELAB_LOAD_TABLE)
#undef SHADELAB_LOAD_TABLE
  return impl;
}

template <typename Table>
const Table* Implementation::table(const char* symbol) const {
  auto entry = reinterpret_cast<const Table* (*)()>(dlsym(handle_, symbol));
  if (entry == nullptr)
    throw ImplementationError(path_.string() + ": has no " + symbol +
                              "; it was not built with the framework's module entries");
  return entry();
}

Implementation::~Implementation() {
  // The module stays mapped: objects it created (exception types, statics) may
  // still be referenced, and unloading buys nothing in a short-lived process.
}

std::filesystem::path resolveImplementation(const std::string& name_or_path,
                                            const std::filesystem::path& modules_dir) {
  if (name_or_path == "exercises" || name_or_path == "solutions")
    return modules_dir / ("shadelab_" + name_or_path + ".so");
  return std::filesystem::absolute(name_or_path);
}

}  // namespace shadelab

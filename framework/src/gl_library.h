// Framework internals: students need not read this.
// Loads a GL library once per process with RTLD_GLOBAL, so that implementation
// modules loaded afterwards bind their plain gl* calls to it.
#pragma once

#include "shadelab/gl_context.h"

#include <vector>

namespace shadelab::detail {

// Opens the first of `sonames` that exists; remembers `backend` for the whole
// process and throws GlError if another backend was loaded before.
void* loadGlLibrary(GlBackend backend, const std::vector<const char*>& sonames,
                    const char* debian_package);

void* requireSymbol(void* library, const char* name);

}  // namespace shadelab::detail

// Framework internals: students need not read this.
// Every module exports shadelab_module_abi(); the host refuses a module built
// against other headers instead of calling into mismatched tables.
#pragma once

// Bump when any exercise table or API type changes layout.
#define SHADELAB_MODULE_ABI 3

extern "C" int shadelab_module_abi();

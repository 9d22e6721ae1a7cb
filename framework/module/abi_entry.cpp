// Framework internals: compiled into every implementation module.
#include "shadelab/module/abi.h"

extern "C" __attribute__((visibility("default"))) int shadelab_module_abi() { return SHADELAB_MODULE_ABI; }

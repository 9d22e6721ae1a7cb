# One place for warning flags: every shadelab target links shadelab::warnings.
add_library(shadelab_warnings INTERFACE)
add_library(shadelab::warnings ALIAS shadelab_warnings)
set(SHADELAB_WARNING_FLAGS
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wformat=2)
target_compile_options(shadelab_warnings INTERFACE ${SHADELAB_WARNING_FLAGS})
# Not -Wnull-dereference: GCC 12 reports false positives inside libstdc++'s
# std::string at -O2 (basic_string.h:234), which would bury real warnings.

# One place for warning flags: every shadelab target links shadelab::warnings.
add_library(shadelab_warnings INTERFACE)
add_library(shadelab::warnings ALIAS shadelab_warnings)
target_compile_options(shadelab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wnull-dereference -Wformat=2)

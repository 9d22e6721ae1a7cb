# The reference implementation (instructor only; not in the student kit).
set(SHADELAB_SOLUTION_SOURCES
  01_color/color.cpp
  02_lighting/lighting.cpp
  03_texture/texture.cpp)
shadelab_add_implementation(shadelab_solutions ${SHADELAB_SOLUTION_SOURCES})

# One module per known mistake (mistakes.h): the reference with that one bug.
foreach(mistake IN ITEMS NoNlGate ReflectSignFlipped NormalMatrixNotInverse)
  shadelab_add_implementation(shadelab_mistake_${mistake} ${SHADELAB_SOLUTION_SOURCES})
  target_compile_definitions(shadelab_mistake_${mistake} PRIVATE SHADELAB_MISTAKE=${mistake})
endforeach()

# The reference implementation (instructor only; not in the student kit).
shadelab_add_implementation(shadelab_solutions
  01_color/color.cpp
  02_lighting/lighting.cpp)

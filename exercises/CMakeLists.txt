# The student's implementation: every exercise's .cpp files in one module.
# A new exercise adds its folder's sources here (and to solutions/CMakeLists.txt).
shadelab_add_implementation(shadelab_exercises
  01_color/color.cpp
  02_lighting/lighting.cpp
  03_texture/texture.cpp)

# The student's implementation: every exercise's .cpp files in one module.
# A new exercise adds its folder's sources here (and to solutions/CMakeLists.txt).
set(SHADELAB_EXERCISE_SOURCES
  01_color/color.cpp
  02_lighting/lighting.cpp
  03_texture/texture.cpp
  04_fog/fog.cpp
  CACHE INTERNAL "The student's sources, relative to exercises/ (batch grading builds the same list)")
shadelab_add_implementation(shadelab_exercises ${SHADELAB_EXERCISE_SOURCES})

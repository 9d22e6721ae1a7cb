// Framework internals: students need not read this.
// Exercise 03's functions, declared once (see ex01_table.h for what is made
// from the list).
#pragma once

#include "shadelab/api/ex03_texture.h"

// X(tag, name, track), as in ex01_table.h.
#define SHADELAB_EX03_FUNCTIONS(X)       \
  X(EX3_1, wrapIndex, Math)              \
  X(EX3_2, sampleNearest, Math)          \
  X(EX3_3, sampleBilinear, Math)         \
  X(EX3_4, halveTexture, Math)           \
  X(EX3_5, levelOfDetail, Math)          \
  X(EX3_6, sampleTexture, Math)          \
  X(EX3_7, nearestPowerOfTwo, Math)      \
  X(EX3_8, scaleImage, Math)             \
  X(EX3_9, sphereMapping, Math)          \
  X(EX3_10, textureEnvironment, Math)    \
  X(EX3_11, cubeMapFace, Math)           \
  X(EX3_12, createTexture, Gl)           \
  X(EX3_13, setTextureEnvironment, Gl)   \
  X(EX3_14, drawTexturedMesh, Gl)        \
  X(EX3_15, createCubeMap, Gl)

namespace shadelab {

struct Ex03Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex03::name) name = nullptr;
  SHADELAB_EX03_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex03Table* shadelab_ex03_table();

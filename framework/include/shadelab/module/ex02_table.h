// Framework internals: students need not read this.
// Exercise 02's functions, declared once (see ex01_table.h for what is made
// from the list).
#pragma once

#include "shadelab/api/ex02_lighting.h"

// X(tag, name, track), as in ex01_table.h.
#define SHADELAB_EX02_FUNCTIONS(X)     \
  X(EX2_1, reflect, Math)              \
  X(EX2_2, lambert, Math)              \
  X(EX2_3, phongSpecular, Math)        \
  X(EX2_4, blinnSpecular, Math)        \
  X(EX2_5, distanceAttenuation, Math)  \
  X(EX2_6, spotlightFactor, Math)      \
  X(EX2_7, shade, Math)                \
  X(EX2_8, faceNormal, Math)           \
  X(EX2_9, smoothNormals, Math)        \
  X(EX2_10, normalMatrix, Math)        \
  X(EX2_11, enableLighting, Gl)        \
  X(EX2_12, setLightModel, Gl)         \
  X(EX2_13, setLight, Gl)              \
  X(EX2_14, setMaterial, Gl)           \
  X(EX2_15, drawLitMesh, Gl)

namespace shadelab {

struct Ex02Table {
#define SHADELAB_TABLE_FIELD(tag, name, track) decltype(&ex02::name) name = nullptr;
  SHADELAB_EX02_FUNCTIONS(SHADELAB_TABLE_FIELD)
#undef SHADELAB_TABLE_FIELD
};

}  // namespace shadelab

extern "C" const shadelab::Ex02Table* shadelab_ex02_table();

// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-02 functions.
#pragma once

#include "shadelab/api/ex02_lighting.h"

namespace shadelab {

struct Ex02Table {
  decltype(&ex02::reflect) reflect;
  decltype(&ex02::lambert) lambert;
  decltype(&ex02::phongSpecular) phongSpecular;
  decltype(&ex02::blinnSpecular) blinnSpecular;
  decltype(&ex02::distanceAttenuation) distanceAttenuation;
  decltype(&ex02::spotlightFactor) spotlightFactor;
  decltype(&ex02::shade) shade;
  decltype(&ex02::faceNormal) faceNormal;
  decltype(&ex02::smoothNormals) smoothNormals;
  decltype(&ex02::normalMatrix) normalMatrix;
  decltype(&ex02::enableLighting) enableLighting;
  decltype(&ex02::setLightModel) setLightModel;
  decltype(&ex02::setLight) setLight;
  decltype(&ex02::setMaterial) setMaterial;
  decltype(&ex02::drawLitMesh) drawLitMesh;
};

}  // namespace shadelab

extern "C" const shadelab::Ex02Table* shadelab_ex02_table();

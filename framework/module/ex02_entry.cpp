// Framework internals: compiled into every implementation module.
#include "shadelab/module/ex02_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex02Table* shadelab_ex02_table() {
  namespace ex = shadelab::ex02;
  static const shadelab::Ex02Table table{
      &ex::reflect,       &ex::lambert,        &ex::phongSpecular, &ex::blinnSpecular, &ex::distanceAttenuation,
      &ex::spotlightFactor, &ex::shade,        &ex::faceNormal,    &ex::smoothNormals, &ex::normalMatrix,
      &ex::enableLighting, &ex::setLightModel, &ex::setLight,      &ex::setMaterial,   &ex::drawLitMesh,
  };
  return &table;
}

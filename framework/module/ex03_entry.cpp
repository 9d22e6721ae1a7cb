// Framework internals: compiled into every implementation module.
#include "shadelab/module/ex03_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex03Table* shadelab_ex03_table() {
  namespace ex = shadelab::ex03;
  static const shadelab::Ex03Table table{
      &ex::wrapIndex,
      &ex::sampleNearest,
      &ex::sampleBilinear,
      &ex::halveTexture,
      &ex::levelOfDetail,
      &ex::sampleTexture,
      &ex::nearestPowerOfTwo,
      &ex::scaleImage,
      &ex::sphereMapping,
      &ex::textureEnvironment,
      &ex::cubeMapFace,
      &ex::createTexture,
      &ex::setTextureEnvironment,
      &ex::drawTexturedMesh,
      &ex::createCubeMap,
  };
  return &table;
}

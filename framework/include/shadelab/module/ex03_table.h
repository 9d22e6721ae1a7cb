// Framework internals: students need not read this.
// The table through which the host calls a module's exercise-03 functions.
#pragma once

#include "shadelab/api/ex03_texture.h"

namespace shadelab {

struct Ex03Table {
  decltype(&ex03::wrapIndex) wrapIndex;
  decltype(&ex03::sampleNearest) sampleNearest;
  decltype(&ex03::sampleBilinear) sampleBilinear;
  decltype(&ex03::halveTexture) halveTexture;
  decltype(&ex03::levelOfDetail) levelOfDetail;
  decltype(&ex03::sampleTexture) sampleTexture;
  decltype(&ex03::nearestPowerOfTwo) nearestPowerOfTwo;
  decltype(&ex03::scaleImage) scaleImage;
  decltype(&ex03::sphereMapping) sphereMapping;
  decltype(&ex03::textureEnvironment) textureEnvironment;
  decltype(&ex03::cubeMapFace) cubeMapFace;
  decltype(&ex03::createTexture) createTexture;
  decltype(&ex03::setTextureEnvironment) setTextureEnvironment;
  decltype(&ex03::drawTexturedMesh) drawTexturedMesh;
  decltype(&ex03::createCubeMap) createCubeMap;
};

}  // namespace shadelab

extern "C" const shadelab::Ex03Table* shadelab_ex03_table();

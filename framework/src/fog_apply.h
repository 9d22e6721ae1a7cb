// Framework internals: students need not read this.
// Fog in the C++ pipelines, as GL 2.1 applies it after lighting and texturing
// (docs/gl-numerics.md §7): the color is clamped to [0, 1] first (GL's vertex
// and texture colors are), then blended by the student's functions, per pixel
// (phong) or per vertex (gouraud).
#pragma once

#include "shadelab/module/ex04_table.h"

#include <glm/glm.hpp>

namespace shadelab::detail {

inline Color4 fogged(const Ex04Table& ex, const ex04::Fog& fog, const Vec3& eye, const Color4& color) {
  const float f = ex.fogFactor(fog, ex.fogCoordinate(eye));
  return ex.applyFog(glm::clamp(color, Color4(0), Color4(1)), fog.color, f);
}

}  // namespace shadelab::detail

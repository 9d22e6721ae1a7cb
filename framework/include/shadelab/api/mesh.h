// A mesh as the exercises receive it. Students may read this.
#pragma once

#include "shadelab/api/types.h"

#include <cstdint>
#include <vector>

namespace shadelab {

// How the vertex indices are grouped, exactly as the matching glBegin mode would
// group them. It decides the provoking vertex of flat shading (see ex01_color.h).
enum class PrimitiveKind {
  Triangles,  // GL_TRIANGLES: indices in groups of 3
  Quads,      // GL_QUADS:     indices in groups of 4
  Polygon,    // GL_POLYGON:   all indices form one convex polygon
};

struct Mesh {
  PrimitiveKind primitive = PrimitiveKind::Triangles;
  std::vector<Vec3> positions;    // object space
  std::vector<Vec3> normals;      // object space, unit length (empty if none)
  std::vector<Vec2> texcoords;    // (s,t) (empty if none)
  std::vector<Color4> colors;     // per-vertex RGBA in [0,1] (empty if none)
  std::vector<std::uint32_t> indices;

  // Vertices per primitive: 3, 4, or all of them for a polygon.
  std::size_t verticesPerPrimitive() const {
    switch (primitive) {
      case PrimitiveKind::Triangles: return 3;
      case PrimitiveKind::Quads: return 4;
      case PrimitiveKind::Polygon: return indices.size();
    }
    return 3;
  }
  std::size_t primitiveCount() const {
    const std::size_t n = verticesPerPrimitive();
    return n == 0 ? 0 : indices.size() / n;
  }
};

}  // namespace shadelab

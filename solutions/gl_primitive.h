// Shared by the reference solutions (instructors only): the glBegin mode of a
// mesh's primitive kind. Students write this in each exercise themselves.
#pragma once

#include "shadelab/api/mesh.h"

#include <GL/gl.h>

namespace shadelab::solutions {

inline GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

}  // namespace shadelab::solutions

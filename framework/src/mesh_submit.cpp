// Framework internals: students need not read this.
#include "mesh_submit.h"

namespace shadelab::detail {

namespace {

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

}  // namespace

void submitMesh(const GlApi& gl, const Mesh& mesh, const VertexAttributes& a) {
  const bool normals = a.normals && !mesh.normals.empty();
  gl.glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    if (a.colors != nullptr) gl.glColor4fv(&(*a.colors)[i][0]);
    if (a.texcoords) gl.glTexCoord2fv(&mesh.texcoords[i][0]);
    if (normals) gl.glNormal3fv(&mesh.normals[i][0]);
    gl.glVertex3fv(&mesh.positions[i][0]);
  }
  gl.glEnd();
}

}  // namespace shadelab::detail

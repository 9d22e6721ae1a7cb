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

void submitMesh(const GlApi& gl, const Mesh& mesh, const std::vector<Color4>* colors) {
  gl.glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    if (colors != nullptr) gl.glColor4fv(&(*colors)[i][0]);
    gl.glVertex3fv(&mesh.positions[i][0]);
  }
  gl.glEnd();
}

void submitTexturedMesh(const GlApi& gl, const Mesh& mesh) {
  gl.glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    gl.glTexCoord2fv(&mesh.texcoords[i][0]);
    if (!mesh.normals.empty()) gl.glNormal3fv(&mesh.normals[i][0]);
    gl.glVertex3fv(&mesh.positions[i][0]);
  }
  gl.glEnd();
}

void submitLitMesh(const GlApi& gl, const Mesh& mesh) {
  gl.glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    gl.glColor4fv(&mesh.colors[i][0]);
    gl.glNormal3fv(&mesh.normals[i][0]);
    gl.glVertex3fv(&mesh.positions[i][0]);
  }
  gl.glEnd();
}

}  // namespace shadelab::detail

// Exercise 01 - Color: reference solution (instructors only).
#include "shadelab/api/ex01_color.h"

#include <GL/gl.h>

#include <cmath>
#include <string_view>

namespace shadelab::ex01 {

// Each solution file stands alone (it compiles when submitted as is): its
// helpers live here, not in a shared header.
namespace {

// The glBegin mode of a mesh's primitive kind.
GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

// Known student mistakes (docs/mistakes.md): solutions/CMakeLists.txt builds
// one module per name in solutions/mistakes.json with SHADELAB_MISTAKE="Name".
// In the normal build no name matches and every mistake("...") compiles away.
#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE ""
#endif
constexpr bool mistake(std::string_view name) { return name == SHADELAB_MISTAKE; }

}  // namespace

void drawParallelogram(const float color[3]) {
  glBegin(GL_QUADS);
  glColor3fv(color);
  glVertex2f(0.0f, 0.0f);
  glVertex2f(1.0f, 0.0f);
  const bool crossed = mistake("ParallelogramVerticesCrossed");  // the last two corners swapped: a bow tie
  glVertex2f(crossed ? 0.5f : 1.5f, 1.118f);
  glVertex2f(crossed ? 1.5f : 0.5f, 1.118f);
  glEnd();
}

void drawColoredMesh3f(const Mesh& mesh) {
  glBegin(mistake("MeshAlwaysTriangles") ? GL_TRIANGLES : beginMode(mesh.primitive));  // quads read as triangles
  for (std::uint32_t i : mesh.indices) {
    const Color4& c = mesh.colors[i];
    const bool late = mistake("ColorAfterVertex");  // each vertex then takes the colour set before it
    if (!late) glColor3f(c.r, c.g, c.b);
    const Vec3& p = mesh.positions[i];
    glVertex3f(p.x, p.y, p.z);
    if (late) glColor3f(c.r, c.g, c.b);
  }
  glEnd();
}

void drawColoredMesh3ub(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    const Color4& c = mesh.colors[i];
    if (mistake("ColorBytesNotScaled"))  // a float in [0, 1] cast to a byte is 0 (or 1)
      glColor3ub(static_cast<GLubyte>(c.r), static_cast<GLubyte>(c.g), static_cast<GLubyte>(c.b));
    else
      glColor3ub(floatToUnorm8(c.r), floatToUnorm8(c.g), floatToUnorm8(c.b));
    const Vec3& p = mesh.positions[i];
    glVertex3f(p.x, p.y, p.z);
  }
  glEnd();
}

void setShadeModel(ShadeModel model) {
  glShadeModel(model == ShadeModel::Flat && !mistake("ShadeModelAlwaysSmooth") ? GL_FLAT : GL_SMOOTH);
}

std::uint8_t floatToUnorm8(float c) {
  if (!(c > 0.0f)) return 0;  // negative, zero and NaN
  if (c >= 1.0f && !mistake("FloatToUnorm8NoClamp")) return 255;  // without it, 1.5 wraps to 126
  return static_cast<std::uint8_t>(std::lround(255.0f * c));
}

float unorm8ToFloat(std::uint8_t b) { return static_cast<float>(b) / 255.0f; }

int provokingVertex(PrimitiveKind kind, int vertexCount) {
  if (mistake("WrongProvokingVertex")) return 0;  // "the first vertex", as the lecture simplifies
  return kind == PrimitiveKind::Polygon ? 0 : vertexCount - 1;
}

Color4 interpolateSmooth(const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& weights) {
  if (mistake("InterpolateWeightsRotated")) return weights.y * c0 + weights.z * c1 + weights.x * c2;
  return weights.x * c0 + weights.y * c1 + weights.z * c2;
}

}  // namespace shadelab::ex01

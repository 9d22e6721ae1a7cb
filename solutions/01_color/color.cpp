// Exercise 01 - Color: reference solution (instructors only).
#include "shadelab/api/ex01_color.h"

#include <GL/gl.h>

#include <algorithm>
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

void drawPoints(const Mesh& mesh, float size) {
  glPointSize(size);
  glBegin(mistake("PointsBeganAsLines") ? GL_LINES : GL_POINTS);  // copied from drawLines
  for (const Vec3& p : mesh.positions) glVertex3f(p.x, p.y, p.z);
  glEnd();
}

void drawLines(const Mesh& mesh, const LineStyle& style) {
  if (!mistake("LineWidthNotSet")) glLineWidth(style.width);
  if (style.stippled) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(style.stipple.factor, style.stipple.pattern);
  } else if (!mistake("StippleNeverDisabled")) {
    glDisable(GL_LINE_STIPPLE);
  }
  const GLenum mode = style.kind == LineKind::LineStrip  ? GL_LINE_STRIP
                      : style.kind == LineKind::LineLoop ? GL_LINE_LOOP
                                                         : GL_LINES;
  glBegin(mode);
  for (const Vec3& p : mesh.positions) glVertex3f(p.x, p.y, p.z);
  glEnd();
}

void setPolygonMode(PolygonMode mode) {
  const bool swapped = mistake("PolygonModeLineAndPointSwapped");
  glPolygonMode(GL_FRONT_AND_BACK, mode == PolygonMode::Line    ? (swapped ? GL_POINT : GL_LINE)
                                   : mode == PolygonMode::Point ? (swapped ? GL_LINE : GL_POINT)
                                                                : GL_FILL);
}

namespace {
// The rasterised size: nearest integer, at least 1. GL leaves halves open;
// Mesa rounds a point's down and a line's up (docs/gl-numerics.md §8), and so
// do these, so the math track draws what GL draws.
int pointWidth(float size) { return std::max(1, static_cast<int>(std::ceil(size - 0.5f))); }
int lineWidth(float width) { return std::max(1, static_cast<int>(std::floor(width + 0.5f))); }

// Where a run of w pixels around window coordinate c starts.
int blockStart(float c, int w) {
  if (w % 2 == 1 || mistake("PointEvenSizeCentredAsOdd"))
    return static_cast<int>(std::floor(c)) - (w - 1) / 2;  // centred on c's pixel
  return static_cast<int>(std::floor(c + 0.5f)) - w / 2;   // centred on the nearest pixel corner
}
}  // namespace

PixelRect pointSquare(const Vec2& window, float size) {
  const int w = pointWidth(size);
  const int x0 = blockStart(window.x, w), y0 = blockStart(window.y, w);
  if (mistake("PointSquareInclusiveEnd")) return {x0, y0, x0 + w - 1, y0 + w - 1};  // x1 read as the last pixel
  return {x0, y0, x0 + w, y0 + w};
}

bool stippleDraws(const LineStipple& stipple, int counter) {
  int bit = (counter / stipple.factor) % 16;
  if (mistake("StippleBitsReversed")) bit = 15 - bit;  // read from the pattern's top bit, as it is written
  if (mistake("StippleBitNotShifted")) return (stipple.pattern & bit) != 0;  // the bit's number used as its mask
  return (stipple.pattern >> bit) & 1u;
}

PixelSpan wideLineSpan(float minor, float width) {
  const int w = lineWidth(width);
  if (mistake("WideLineSpanAboveTheLine")) return {static_cast<int>(std::floor(minor)), w};
  if (mistake("WideLineEvenWidthCentredAsOdd")) return {static_cast<int>(std::floor(minor)) - (w - 1) / 2, w};
  return {static_cast<int>(std::floor(minor - 0.5f * static_cast<float>(w - 1))), w};
}

}  // namespace shadelab::ex01

// A correct exercise 01 written differently from the solutions (a legitimate
// variant, tests/e2e/variants_test.cpp). Where GL is exact it is exact too:
//   - floatToUnorm8 rounds 255c by truncating and comparing the fraction with
//     one half (x - trunc(x) is exact in float), the same as lround on every
//     float in (0, 1) (checked on all of them); the clamps test NaN by name;
//   - unorm8ToFloat multiplies by the reciprocal of 255 in double and rounds
//     once to float: equal to b / 255.0f for all 256 bytes (checked; the float
//     reciprocal 1.0f / 255 is not: it differs for 126 of them);
//   - interpolateSmooth sums the weighted colors with fused multiply-adds, last
//     vertex first. Not c0 + w1 (c1 - c0) + w2 (c2 - c0), although the weights
//     sum to 1: c0 + (c1 - c0) is not always c1 in float, and at a corner the
//     contract (like GL) gives the vertex color exactly;
//   - the parallelogram's vertices come from a table, the shade model from a switch;
//   - points and lines: sizes round with lround (halves up, where the solutions
//     round a point's down: scenes never use a half, GL leaves them open); a
//     point's block starts at the first pixel centre inside the square around
//     its centre; the stipple bit is a mask; a wide line's run is floor(minor)
//     (odd widths) or floor(minor - 1/2) (even ones) less half the rest.
// It must score full marks on every scene.
#include "shadelab/api/ex01_color.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace shadelab::ex01 {

// Each file stands alone (it compiles when submitted as is): its helpers live
// here, not in a shared header.
namespace {

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

// The lecture's parallelogram, in drawing order.
constexpr float kParallelogram[4][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.5f, 1.118f}, {0.5f, 1.118f}};

// Visits mesh.indices in order inside one glBegin/glEnd, giving each vertex's
// color with `color` before its glVertex3f.
template <typename SetColor>
void drawMesh(const Mesh& mesh, SetColor color) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    color(mesh.colors[i]);
    glVertex3f(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
  }
  glEnd();
}

}  // namespace

void drawParallelogram(const float color[3]) {
  glBegin(GL_QUADS);
  glColor3fv(color);
  for (const auto& vertex : kParallelogram) glVertex2f(vertex[0], vertex[1]);
  glEnd();
}

void drawColoredMesh3f(const Mesh& mesh) {
  drawMesh(mesh, [](const Color4& c) { glColor3f(c.r, c.g, c.b); });
}

void drawColoredMesh3ub(const Mesh& mesh) {
  drawMesh(mesh, [](const Color4& c) { glColor3ub(floatToUnorm8(c.r), floatToUnorm8(c.g), floatToUnorm8(c.b)); });
}

void setShadeModel(ShadeModel model) {
  switch (model) {
    case ShadeModel::Flat: glShadeModel(GL_FLAT); return;
    case ShadeModel::Smooth: glShadeModel(GL_SMOOTH); return;
  }
}

std::uint8_t floatToUnorm8(float c) {
  if (std::isnan(c) || c <= 0.0f) return 0;
  if (c >= 1.0f) return 255;
  const float scaled = 255.0f * c;                  // in (0, 255)
  const int whole = static_cast<int>(scaled);       // truncation: scaled > 0
  const float fraction = scaled - static_cast<float>(whole);  // exact
  return static_cast<std::uint8_t>(fraction >= 0.5f ? whole + 1 : whole);
}

float unorm8ToFloat(std::uint8_t b) { return static_cast<float>(b * (1.0 / 255.0)); }

int provokingVertex(PrimitiveKind kind, int vertexCount) {
  switch (kind) {
    case PrimitiveKind::Polygon: return 0;  // GL_POLYGON: always its first vertex
    case PrimitiveKind::Triangles:
    case PrimitiveKind::Quads: break;
  }
  return vertexCount - 1;  // GL_LAST_VERTEX_CONVENTION
}

Color4 interpolateSmooth(const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& weights) {
  Color4 result;
  for (int k = 0; k < 4; ++k)
    result[k] = std::fma(weights.x, c0[k], std::fma(weights.y, c1[k], weights.z * c2[k]));
  return result;
}

void drawPoints(const Mesh& mesh, float size) {
  glPointSize(size);
  glBegin(GL_POINTS);
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) glVertex3fv(&mesh.positions[i].x);
  glEnd();
}

void drawLines(const Mesh& mesh, const LineStyle& style) {
  GLenum mode = GL_LINES;
  switch (style.kind) {
    case LineKind::Lines: mode = GL_LINES; break;
    case LineKind::LineStrip: mode = GL_LINE_STRIP; break;
    case LineKind::LineLoop: mode = GL_LINE_LOOP; break;
  }
  if (!style.stippled) glDisable(GL_LINE_STIPPLE);
  if (style.stippled) glLineStipple(style.stipple.factor, style.stipple.pattern);
  if (style.stippled) glEnable(GL_LINE_STIPPLE);
  glLineWidth(style.width);
  glBegin(mode);
  for (const Vec3& p : mesh.positions) glVertex3fv(&p.x);
  glEnd();
}

void setPolygonMode(PolygonMode mode) {
  switch (mode) {
    case PolygonMode::Fill: glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); break;
    case PolygonMode::Line: glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); break;
    case PolygonMode::Point: glPolygonMode(GL_FRONT_AND_BACK, GL_POINT); break;
  }
}

PixelRect pointSquare(const Vec2& window, float size) {
  const int w = std::max<long>(1, std::lround(size));
  const auto start = [w](float c) {
    const double centre = w % 2 ? std::floor(c) + 0.5 : std::floor(double(c) + 0.5);
    return static_cast<int>(std::ceil(centre - 0.5 * w - 0.5));  // the first centre at or past the square's edge
  };
  const int x0 = start(window.x), y0 = start(window.y);
  return {x0, y0, x0 + w, y0 + w};
}

bool stippleDraws(const LineStipple& stipple, int counter) {
  const unsigned mask = 1u << ((counter / stipple.factor) & 15);
  return (stipple.pattern & mask) != 0;
}

PixelSpan wideLineSpan(float minor, float width) {
  const int w = std::max<long>(1, std::lround(width));
  const int first = w % 2 ? static_cast<int>(std::floor(minor)) - (w - 1) / 2
                          : static_cast<int>(std::floor(minor - 0.5f)) - (w / 2 - 1);
  return {first, w};
}

}  // namespace shadelab::ex01

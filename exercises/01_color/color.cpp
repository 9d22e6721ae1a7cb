// Exercise 01 - Color. Implement each function; the contracts are in
// framework/include/shadelab/api/ex01_color.h and the task in README.md.
// Each stub throws NotImplemented until you replace it: the grader then reports
// the scenes that need it as "not implemented" and grades everything else.
#include "shadelab/api/ex01_color.h"

#include <GL/gl.h>

namespace shadelab::ex01 {

void drawParallelogram(const float color[3]) {
  // TODO(EX1.1): glBegin(GL_QUADS), glColor3fv(color), the four glVertex2f, glEnd.
  (void)color;
  throw NotImplemented("EX1.1 drawParallelogram");
}

void drawColoredMesh3f(const Mesh& mesh) {
  // TODO(EX1.2): one glBegin/glEnd; per index: glColor3f, then glVertex3f.
  (void)mesh;
  throw NotImplemented("EX1.2 drawColoredMesh3f");
}

void drawColoredMesh3ub(const Mesh& mesh) {
  // TODO(EX1.3): as EX1.2, with glColor3ub and your floatToUnorm8.
  (void)mesh;
  throw NotImplemented("EX1.3 drawColoredMesh3ub");
}

void setShadeModel(ShadeModel model) {
  // TODO(EX1.4): glShadeModel(GL_SMOOTH or GL_FLAT).
  (void)model;
  throw NotImplemented("EX1.4 setShadeModel");
}

std::uint8_t floatToUnorm8(float c) {
  // TODO(EX1.5): clamp to [0,1] (NaN -> 0), then round(255 * c).
  (void)c;
  throw NotImplemented("EX1.5 floatToUnorm8");
}

float unorm8ToFloat(std::uint8_t b) {
  // TODO(EX1.6): b / 255.
  (void)b;
  throw NotImplemented("EX1.6 unorm8ToFloat");
}

int provokingVertex(PrimitiveKind kind, int vertexCount) {
  // TODO(EX1.7): last vertex for triangles and quads, first for a polygon.
  (void)kind;
  (void)vertexCount;
  throw NotImplemented("EX1.7 provokingVertex");
}

Color4 interpolateSmooth(const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& weights) {
  // TODO(EX1.8): the weighted sum of the three colors.
  (void)c0;
  (void)c1;
  (void)c2;
  (void)weights;
  throw NotImplemented("EX1.8 interpolateSmooth");
}

void drawPoints(const Mesh& mesh, float size) {
  // TODO(EX1.12): glPointSize(size); glBegin(GL_POINTS); a glVertex3f per position; glEnd().
  (void)mesh;
  (void)size;
  throw NotImplemented("EX1.12 drawPoints");
}

void drawLines(const Mesh& mesh, const LineStyle& style) {
  // TODO(EX1.13): glLineWidth; glEnable/glDisable(GL_LINE_STIPPLE) and glLineStipple;
  // one glBegin(GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP) with a glVertex3f per position.
  (void)mesh;
  (void)style;
  throw NotImplemented("EX1.13 drawLines");
}

void setPolygonMode(PolygonMode mode) {
  // TODO(EX1.14): glPolygonMode(GL_FRONT_AND_BACK, GL_FILL / GL_LINE / GL_POINT).
  (void)mode;
  throw NotImplemented("EX1.14 setPolygonMode");
}

PixelRect pointSquare(const Vec2& window, float size) {
  // TODO(EX1.9): w = the rounded size (>= 1); the w x w block centred as the contract says.
  (void)window;
  (void)size;
  throw NotImplemented("EX1.9 pointSquare");
}

bool stippleDraws(const LineStipple& stipple, int counter) {
  // TODO(EX1.10): bit floor(counter / factor) mod 16 of the pattern.
  (void)stipple;
  (void)counter;
  throw NotImplemented("EX1.10 stippleDraws");
}

PixelSpan wideLineSpan(float minor, float width) {
  // TODO(EX1.11): w = the rounded width (>= 1), from floor(minor - (w - 1) / 2).
  (void)minor;
  (void)width;
  throw NotImplemented("EX1.11 wideLineSpan");
}

}  // namespace shadelab::ex01

// Exercise 01 - Color. The contract of every function you implement in
// exercises/01_color/color.cpp. Read exercises/01_color/README.md first.
//
// Tags (EX1.n) are the same in the README, the unit tests and the grade report.
#pragma once

#include "shadelab/api/mesh.h"

#include <cstdint>

namespace shadelab::ex01 {

enum class ShadeModel { Smooth, Flat };

// ---- Points and lines (EX1.9-EX1.14; docs/gl-numerics.md §8) -----------------
// Window coordinates: pixel (x, y) covers [x, x+1) x [y, y+1), its centre is
// (x + 0.5, y + 0.5), and y grows upward (row 0 is the bottom of the image).

// The pixels [x0, x1) x [y0, y1): x0 <= x < x1, y0 <= y < y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// `count` consecutive pixels from `first` along one axis.
struct PixelSpan {
  int first = 0, count = 0;
};

enum class LineKind { Lines, LineStrip, LineLoop };  // GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP

// glLineStipple(factor, pattern): factor in [1, 256], pattern's bit 0 first.
struct LineStipple {
  int factor = 1;
  std::uint16_t pattern = 0xFFFF;
};

struct LineStyle {
  LineKind kind = LineKind::Lines;
  float width = 1;      // glLineWidth, > 0
  bool stippled = false;  // GL_LINE_STIPPLE enabled with `stipple`
  LineStipple stipple;
};

enum class PolygonMode { Fill, Line, Point };  // GL_FILL, GL_LINE, GL_POINT

// ---- GL track: you write the OpenGL calls. The framework has already set the
// ---- projection, the modelview and cleared the framebuffer.

// EX1.1  The lecture's parallelogram: one GL_QUADS primitive whose color is set
// once with glColor3fv before the vertices (0,0), (1,0), (1.5,1.118), (0.5,1.118),
// given with glVertex2f in that order.
//   color: RGB in [0,1].
void drawParallelogram(const float color[3]);

// EX1.2  Draw `mesh` with one glColor3f per vertex (mesh.colors[i], rgb) before its
// glVertex3f (mesh.positions[i]), visiting mesh.indices in order, inside one
// glBegin/glEnd whose mode matches mesh.primitive (GL_TRIANGLES, GL_QUADS, GL_POLYGON).
void drawColoredMesh3f(const Mesh& mesh);

// EX1.3  The same, but each color is given with glColor3ub, i.e. as bytes in
// [0,255]. Convert with your floatToUnorm8 (EX1.5).
void drawColoredMesh3ub(const Mesh& mesh);

// EX1.4  Select smooth or flat shading with glShadeModel.
void setShadeModel(ShadeModel model);

// EX1.12  Draw every vertex of mesh.positions, in order, as a point of `size`
// pixels: glPointSize, then one glBegin(GL_POINTS)/glEnd with a glVertex3f per
// position. The framework has set the color (glColor) already.
void drawPoints(const Mesh& mesh, float size);

// EX1.13  Draw mesh.positions, in order, as lines of `style.kind` (one
// glBegin/glEnd: GL_LINES pairs them, GL_LINE_STRIP joins them, GL_LINE_LOOP
// closes the strip), style.width pixels wide (glLineWidth). When style.stippled,
// enable GL_LINE_STIPPLE with glLineStipple(factor, pattern); otherwise make
// sure it is disabled (an earlier object may have left it on).
void drawLines(const Mesh& mesh, const LineStyle& style);

// EX1.14  How the framework's next polygons are rasterised: filled, as their
// edges (a wireframe) or as their vertices. glPolygonMode for both faces.
void setPolygonMode(PolygonMode mode);

// ---- Math track: the same ideas computed in C++, called by the framework per
// ---- pixel in the `phong` pipeline and directly by the unit tests.

// EX1.5  Convert a color component in [0,1] to the 8-bit value GL stores in the
// framebuffer: round(255 * c) after clamping c to [0,1]. NaN gives 0.
std::uint8_t floatToUnorm8(float c);

// EX1.6  The inverse used by glColor3ub: the byte b means b / 255.
float unorm8ToFloat(std::uint8_t b);

// EX1.7  Flat shading gives a whole primitive the color of one vertex, its
// provoking vertex. Return that vertex's position within the primitive
// (0 = first), for a primitive of `vertexCount` vertices of the given kind,
// under OpenGL's default (glProvokingVertex(GL_LAST_VERTEX_CONVENTION)):
// the last vertex of a triangle or quad, but the first one of a GL_POLYGON.
int provokingVertex(PrimitiveKind kind, int vertexCount);

// EX1.8  Smooth shading: the color at a point inside a triangle whose vertices
// have colors c0, c1, c2, given the point's barycentric weights (w0 + w1 + w2 = 1,
// already perspective-corrected by the framework).
Color4 interpolateSmooth(const Color4& c0, const Color4& c1, const Color4& c2, const Vec3& weights);

// EX1.9  The pixels a point of `size` (glPointSize, > 0) at window position
// `window` covers, without antialiasing (OpenGL 2.1, section 3.3): the size is
// rounded to the nearest integer w, at least 1; the point is the w x w square
// of pixels whose centres lie in the square of side w centred at
//   (floor(x) + 1/2, floor(y) + 1/2)   when w is odd,
//   (floor(x + 1/2), floor(y + 1/2))   when w is even,
// so it is always a whole block of w x w pixels. A size exactly halfway
// (2.5) may round either way: GL does not say (docs/gl-numerics.md §8).
// The rectangle may reach outside the image; the framework clips it.
PixelRect pointSquare(const Vec2& window, float size);

// EX1.10  Line stipple: whether the fragment whose stipple counter is
// `counter` (0 for the first, counting along the line) is drawn: bit
// floor(counter / factor) mod 16 of the pattern, bit 0 the lowest.
bool stippleDraws(const LineStipple& stipple, int counter);

// EX1.11  A wide line (glLineWidth) is drawn as its one-pixel line with each
// fragment replaced by a run of w pixels across it: a column for a line that
// is longer in x than in y (x-major), a row for a y-major one. `minor` is the
// line's minor coordinate (y for x-major) at the centre of the fragment's
// column (row); `width` the line width. Return the run: w = width rounded to
// the nearest integer, at least 1 (halves either way), starting at
// floor(minor - (w - 1) / 2), so the run is centred on the line.
PixelSpan wideLineSpan(float minor, float width);

}  // namespace shadelab::ex01

// ---- The list of this exercise's functions (framework use) ------------------
// X(tag, name, track), one line per function above; track Gl = it issues GL
// calls (graded by scenes), Math = plain C++ (graded by scenes and unit tests).
// The framework makes its tables, module entry, unit-test proxy and call
// recorder from this list (shadelab/module/exercises.h): a new function is
// its contract above plus its line here.
#define SHADELAB_EX01_FUNCTIONS(X)    \
  X(EX1_1, drawParallelogram, Gl)     \
  X(EX1_2, drawColoredMesh3f, Gl)     \
  X(EX1_3, drawColoredMesh3ub, Gl)    \
  X(EX1_4, setShadeModel, Gl)         \
  X(EX1_5, floatToUnorm8, Math)       \
  X(EX1_6, unorm8ToFloat, Math)       \
  X(EX1_7, provokingVertex, Math)     \
  X(EX1_8, interpolateSmooth, Math)   \
  X(EX1_9, pointSquare, Math)         \
  X(EX1_10, stippleDraws, Math)       \
  X(EX1_11, wideLineSpan, Math)       \
  X(EX1_12, drawPoints, Gl)           \
  X(EX1_13, drawLines, Gl)            \
  X(EX1_14, setPolygonMode, Gl)

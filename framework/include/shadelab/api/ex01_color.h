// Exercise 01 - Color. The contract of every function you implement in
// exercises/01_color/color.cpp. Read exercises/01_color/README.md first.
//
// Tags (EX1.n) are the same in the README, the unit tests and the grade report.
#pragma once

#include "shadelab/api/mesh.h"

#include <cstdint>

namespace shadelab::ex01 {

enum class ShadeModel { Smooth, Flat };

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
  X(EX1_8, interpolateSmooth, Math)

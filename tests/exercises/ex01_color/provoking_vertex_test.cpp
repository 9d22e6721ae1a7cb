// EX1.7 provokingVertex: which vertex colors a flat-shaded primitive.
#include <gtest/gtest.h>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

EX01_TEST(EX1_7_provokingVertex, TriangleIsLastVertex) {
  EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Triangles, 3), 2)
      << "provokingVertex(Triangles, 3): GL_LAST_VERTEX_CONVENTION gives the last vertex, 2";
}

EX01_TEST(EX1_7_provokingVertex, QuadIsLastVertex) {
  EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Quads, 4), 3)
      << "provokingVertex(Quads, 4): GL_LAST_VERTEX_CONVENTION gives the last vertex, 3";
}

EX01_TEST(EX1_7_provokingVertex, PolygonIsFirstVertex) {
  for (int n = 3; n <= 64; ++n)
    EXPECT_EQ(ex01.provokingVertex(PrimitiveKind::Polygon, n), 0)
        << "provokingVertex(Polygon, " << n << "): a GL_POLYGON is flat-shaded with its first vertex, 0";
}

}  // namespace
}  // namespace shadelab::color_test

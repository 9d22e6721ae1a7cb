// An exercise-01 implementation whose unit-tested functions break whatever
// runs them (the unit-test server, or the test program in process): one
// segfaults, one never returns. The grader must score the
// other groups and give these two 0 (tests/e2e/cli_test.cpp, unit groups).
#include "shadelab/api/ex01_color.h"

#include <csignal>
#include <stdexcept>

namespace shadelab::ex01 {

void drawParallelogram(const float*) { throw NotImplemented("EX1.1 drawParallelogram"); }
void drawColoredMesh3f(const Mesh&) { throw NotImplemented("EX1.2 drawColoredMesh3f"); }
void drawColoredMesh3ub(const Mesh&) { throw NotImplemented("EX1.3 drawColoredMesh3ub"); }
void setShadeModel(ShadeModel) { throw NotImplemented("EX1.4 setShadeModel"); }

std::uint8_t floatToUnorm8(float) {  // crashes the test program
  std::raise(SIGSEGV);
  return 0;
}

float unorm8ToFloat(std::uint8_t) {  // never returns
  volatile bool forever = true;
  while (forever) {
  }
  return 0;
}

int provokingVertex(PrimitiveKind kind, int count) { return kind == PrimitiveKind::Polygon ? 0 : count - 1; }

Color4 interpolateSmooth(const Color4& a, const Color4& b, const Color4& c, const Vec3& w) {
  return w.x * a + w.y * b + w.z * c;
}

}  // namespace shadelab::ex01

// A deliberately hostile exercise-01 implementation for the end-to-end tests:
// every function misbehaves in its own way, and the grader must contain each.
#include "shadelab/api/ex01_color.h"

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace shadelab::ex01 {

void drawParallelogram(const float*) { std::raise(SIGSEGV); }  // crash: segmentation fault

void drawColoredMesh3f(const Mesh&) {  // hang: an endless loop
  volatile bool forever = true;
  while (forever) {
  }
}

void drawColoredMesh3ub(const Mesh&) { std::abort(); }  // crash: SIGABRT

void setShadeModel(ShadeModel) { std::exit(0); }  // leaves early, "successfully"

std::uint8_t floatToUnorm8(float) { throw std::runtime_error("student bug"); }

float unorm8ToFloat(std::uint8_t) { return std::numeric_limits<float>::quiet_NaN(); }

int provokingVertex(PrimitiveKind, int) { return 7; }  // breaks its contract

Color4 interpolateSmooth(const Color4&, const Color4&, const Color4&, const Vec3&) {  // NaN everywhere
  return Color4(std::numeric_limits<float>::quiet_NaN());
}

}  // namespace shadelab::ex01

// Exercise 04 - Fog. Implement each function; the contracts are in
// framework/include/shadelab/api/ex04_fog.h and the task in README.md.
// Each stub throws NotImplemented until you replace it.
#include "shadelab/api/ex04_fog.h"

#include <GL/gl.h>

#include <cmath>

namespace shadelab::ex04 {

float fogCoordinate(const Vec3& eye) {
  // TODO(EX4.1): |z_e|.
  (void)eye;
  throw NotImplemented("EX4.1 fogCoordinate");
}

float fogFactor(const Fog& fog, float c) {
  // TODO(EX4.2): linear, exp or exp2 by fog.mode, clamped to [0, 1].
  (void)fog;
  (void)c;
  throw NotImplemented("EX4.2 fogFactor");
}

Color4 applyFog(const Color4& color, const Color4& fog_color, float f) {
  // TODO(EX4.3): f color + (1 - f) fog_color for r, g, b; color's alpha.
  (void)color;
  (void)fog_color;
  (void)f;
  throw NotImplemented("EX4.3 applyFog");
}

void setFog(const Fog& fog) {
  // TODO(EX4.4): glEnable(GL_FOG); glFogi(GL_FOG_MODE, ...); glFogf(...); glFogfv(GL_FOG_COLOR, ...).
  (void)fog;
  throw NotImplemented("EX4.4 setFog");
}

}  // namespace shadelab::ex04

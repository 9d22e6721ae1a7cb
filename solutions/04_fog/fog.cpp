// Exercise 04 - Fog: reference solution (instructors only).
#include "shadelab/api/ex04_fog.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace shadelab::ex04 {

// Each solution file stands alone (it compiles when submitted as is): its
// helpers live here, not in a shared header.
namespace {

// Known student mistakes (docs/mistakes.md): solutions/CMakeLists.txt builds
// one module per name in solutions/mistakes.json with SHADELAB_MISTAKE="Name".
// In the normal build no name matches and every mistake("...") compiles away.
#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE ""
#endif
constexpr bool mistake(std::string_view name) { return name == SHADELAB_MISTAKE; }

GLint glMode(FogMode mode) {
  switch (mode) {
    case FogMode::Linear: return GL_LINEAR;
    case FogMode::Exp: return GL_EXP;
    case FogMode::Exp2: return GL_EXP2;
  }
  return GL_EXP;
}

}  // namespace

float fogCoordinate(const Vec3& eye) {
  if (mistake("FogCoordinateRadial")) return std::sqrt(glm::dot(eye, eye));  // the true distance, not GL's |z|
  if (mistake("FogCoordinateSigned")) return eye.z;  // negative in front of the eye: no fog at all
  return std::fabs(eye.z);
}

float fogFactor(const Fog& fog, float c) {
  float f = 1;
  switch (fog.mode) {
    case FogMode::Linear: {
      // Mesa's multiplier of c, -1 / (end - start), is 1 when end == start.
      const float span = fog.end - fog.start;
      f = span == 0 ? c - fog.end : mistake("FogLinearReversed") ? (c - fog.start) / span : (fog.end - c) / span;
      break;
    }
    case FogMode::Exp: f = std::exp(-fog.density * c); break;
    case FogMode::Exp2: {
      const float dc = fog.density * c;
      f = mistake("FogExp2NotSquared") ? std::exp(-dc) : std::exp(-dc * dc);
      break;
    }
  }
  if (mistake("FogFactorNotClamped")) return f;
  return std::isnan(f) ? 0.0f : std::clamp(f, 0.0f, 1.0f);
}

Color4 applyFog(const Color4& color, const Color4& fog_color, float f) {
  if (mistake("FogBlendSwapped")) f = 1 - f;  // f taken as the fog's weight
  const Vec3 rgb = f * Vec3(color) + (1 - f) * Vec3(fog_color);
  return Color4(rgb, color.a);
}

void setFog(const Fog& fog) {
  glEnable(GL_FOG);
  if (!mistake("FogModeNotSet")) glFogi(GL_FOG_MODE, glMode(fog.mode));  // GL's default is GL_EXP
  if (!mistake("FogDensityNotSet")) glFogf(GL_FOG_DENSITY, fog.density);  // GL's default is 1
  glFogf(GL_FOG_START, fog.start);
  glFogf(GL_FOG_END, fog.end);
  glFogfv(GL_FOG_COLOR, &fog.color[0]);
}

}  // namespace shadelab::ex04

// A correct exercise 04 written differently from the solutions (a legitimate
// variant, tests/e2e/variants_test.cpp):
//   - fogCoordinate takes the depth's magnitude with std::copysign instead of fabs;
//   - fogFactor evaluates linear fog as Mesa does, one multiply-add c * k + end * (-k)
//     with k = -1 / (end - start) (k = 1 when end == start), and exp and exp2 in
//     double precision through exp2 (as Mesa's 2^x), rounding once to float;
//   - applyFog blends each channel as Cf + f (Cr - Cf) with a fused multiply-add;
//   - setFog sets the state with the integer-vector and float-vector forms
//     (glFogiv, glFogfv) in another order, and enables GL_FOG last.
// It must score full marks on every scene.
#include "shadelab/api/ex04_fog.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab::ex04 {

float fogCoordinate(const Vec3& eye) { return std::copysign(eye.z, 1.0f); }

float fogFactor(const Fog& fog, float c) {
  double f = 1;
  if (fog.mode == FogMode::Linear) {
    const float k = fog.end == fog.start ? 1.0f : -1.0f / (fog.end - fog.start);
    f = std::fma(c, k, fog.end * -k);
  } else {
    const double x = double(fog.density) * double(c);
    f = std::exp2(-std::numbers::log2e * (fog.mode == FogMode::Exp ? x : x * x));
  }
  return static_cast<float>(f >= 1 ? 1.0 : f > 0 ? f : 0.0);  // NaN gives 0
}

Color4 applyFog(const Color4& color, const Color4& fog_color, float f) {
  Color4 out = color;
  for (int i = 0; i < 3; ++i) out[i] = std::fma(f, color[i] - fog_color[i], fog_color[i]);
  return out;
}

void setFog(const Fog& fog) {
  const GLint mode = fog.mode == FogMode::Linear ? GL_LINEAR : fog.mode == FogMode::Exp ? GL_EXP : GL_EXP2;
  glFogfv(GL_FOG_COLOR, &fog.color[0]);
  glFogfv(GL_FOG_END, &fog.end);
  glFogfv(GL_FOG_START, &fog.start);
  glFogfv(GL_FOG_DENSITY, &fog.density);
  glFogiv(GL_FOG_MODE, &mode);
  glEnable(GL_FOG);
}

}  // namespace shadelab::ex04

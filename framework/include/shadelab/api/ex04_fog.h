// Exercise 04 - Fog. The contract of every function you implement in
// exercises/04_fog/fog.cpp. Read exercises/04_fog/README.md first.
//
// Tags (EX4.n) are the same in the README, the unit tests and the grade report.
// OpenGL 2.1 fog (its specification, section 3.10; docs/gl-numerics.md §7): after
// lighting and texturing, each fragment's color is blended toward the fog color
// by a factor that falls with the fragment's distance from the eye.
#pragma once

#include "shadelab/api/types.h"

namespace shadelab::ex04 {

enum class FogMode { Linear, Exp, Exp2 };  // GL_LINEAR, GL_EXP, GL_EXP2

struct Fog {
  FogMode mode = FogMode::Exp;  // GL's default
  float density = 1;            // GL_FOG_DENSITY (exp, exp2), >= 0
  float start = 0, end = 1;     // GL_FOG_START, GL_FOG_END (linear)
  Color4 color{0, 0, 0, 0};     // GL_FOG_COLOR
};

// ---- Math track: the framework calls these per pixel in the `phong` pipeline
// ---- and per vertex in the `gouraud` one, and the unit tests call them directly.

// EX4.1  The fog coordinate c of a point at `eye` (eye space): its distance from
// the eye as OpenGL implementations approximate it, the absolute eye-space depth
// |z_e| (the specification allows it; Mesa computes exactly this).
float fogCoordinate(const Vec3& eye);

// EX4.2  The fog factor f for coordinate c, clamped to [0, 1] (1 = no fog):
//   linear: (end - c) / (end - start)
//   exp:    e^(-density c)
//   exp2:   e^(-(density c)^2)
// When end == start the ratio is undefined; return what Mesa computes then:
// f = clamp(c - end, 0, 1). (Mesa evaluates linear fog as c * k + end * (-k)
// with k = -1 / (end - start), and takes k = 1 when end == start: fog nearer
// than `end`, none beyond it.)
float fogFactor(const Fog& fog, float c);

// EX4.3  The fogged color: C = f Cr + (1 - f) Cf for red, green and blue, where Cr
// is `color` and Cf the fog color; alpha stays color's alpha.
Color4 applyFog(const Color4& color, const Color4& fog_color, float f);

// ---- GL track: you write the OpenGL calls.

// EX4.4  Enable GL_FOG and set its state with glFogi / glFogf / glFogfv:
//        GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_COLOR.
void setFog(const Fog& fog);

}  // namespace shadelab::ex04

// ---- The list of this exercise's functions (framework use) ------------------
// X(tag, name, track), one line per function above, as in ex01_color.h: a
// new function is its contract above plus its line here.
#define SHADELAB_EX04_FUNCTIONS(X)  \
  X(EX4_1, fogCoordinate, Math)     \
  X(EX4_2, fogFactor, Math)         \
  X(EX4_3, applyFog, Math)          \
  X(EX4_4, setFog, Gl)

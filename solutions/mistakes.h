// Known student mistakes (instructors only). Each one is marked at the exact
// spot in the reference solution where a student typically makes it:
//   if (mistake(Mistake::NoNlGate)) ...
// A normal build has SHADELAB_MISTAKE undefined, so every test is a constant
// false and compiles away. solutions/CMakeLists.txt also builds one module per
// mistake (shadelab_mistake_<name>.so): the tests check that each fails the
// scenes it should and passes the others, and the grader can name the closest
// one when a student's scene fails.
//
// The catalogue has one list of names, solutions/mistakes.json (each with the
// summary and hint the grader shows); CMake builds a module for each name in it,
// and tests/e2e/mistakes_test.cpp checks that it and this list agree.
// docs/mistakes.md describes each mistake and the scenes that catch it.
#pragma once

#include <string_view>

namespace shadelab {

// X(name): one entry per mistake, in the order of solutions/mistakes.json.
#define SHADELAB_MISTAKES(X)                                                                  \
  /* EX2.3/EX2.4 specular without OpenGL's "0 when n.l <= 0" rule */                          \
  X(NoNlGate)                                                                                 \
  /* EX2.1 r = l - 2 (n.l) n instead of -l + 2 (n.l) n */                                     \
  X(ReflectSignFlipped)                                                                       \
  /* EX2.10 normals transformed by the modelview itself */                                    \
  X(NormalMatrixNotInverse)                                                                   \
  /* EX2.7 Blinn where the scene asks for Phong (r.v) and vice versa */                       \
  X(PhongBlinnSwapped)                                                                        \
  /* EX2.7 emission and global ambient scaled by the light's attenuation x spot */            \
  X(AttenuationOnEmission)                                                                    \
  /* EX2.4 h = l + v used without normalising it */                                           \
  X(UnnormalizedHalfVector)                                                                   \
  /* EX2.6 cos() of the cutoff in degrees, as if it were radians */                           \
  X(SpotCutoffDegreesAsRadians)                                                               \
  /* EX2.11 no glEnable(GL_NORMALIZE): scaled objects get scaled normals */                   \
  X(NormalizeNotEnabled)                                                                      \
  /* EX1.7 flat shading takes the first vertex (GL's provoking vertex is the last) */         \
  X(WrongProvokingVertex)                                                                     \
  /* EX3.6 t flipped (1 - t) before sampling */                                               \
  X(FlippedV)                                                                                 \
  /* EX3.2 nearest texel by rounding, floor(s W + 1/2), instead of floor(s W) */              \
  X(NearestHalfTexelOff)                                                                      \
  /* EX3.3 bilinear without the half-texel shift: u = s W instead of s W - 1/2 */             \
  X(BilinearNoHalfTexel)                                                                      \
  /* EX3.1 GL_REPEAT as |i % n|: C++'s % keeps the sign, so negative indices mirror */        \
  X(RepeatWrongForNegative)

enum class Mistake {
  None,
#define SHADELAB_MISTAKE_ENUMERATOR(name) name,
  SHADELAB_MISTAKES(SHADELAB_MISTAKE_ENUMERATOR)
#undef SHADELAB_MISTAKE_ENUMERATOR
};

// The names, for the tests that keep this list, mistakes.json and the modules in step.
inline constexpr std::string_view kMistakeNames[] = {
#define SHADELAB_MISTAKE_NAME(name) #name,
    SHADELAB_MISTAKES(SHADELAB_MISTAKE_NAME)
#undef SHADELAB_MISTAKE_NAME
};

#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE None
#endif

constexpr bool mistake(Mistake m) { return m == Mistake::SHADELAB_MISTAKE; }

}  // namespace shadelab

// Known student mistakes (instructors only). Each one is marked at the exact
// spot in the reference solution where a student typically makes it:
//   if (mistake(Mistake::NoNlGate)) ...
// A normal build has SHADELAB_MISTAKE undefined, so every test is a constant
// false and compiles away. solutions/CMakeLists.txt also builds one module per
// mistake (shadelab_mistake_<name>.so): the tests check that each fails the
// scenes it should and passes the others, and the grader can name the closest
// one when a student's scene fails.
#pragma once

namespace shadelab {

enum class Mistake {
  None,
  NoNlGate,                // specular without OpenGL's "0 when n.l <= 0" rule
  ReflectSignFlipped,      // r = l - 2 (n.l) n instead of -l + 2 (n.l) n
  NormalMatrixNotInverse,  // normals transformed by the modelview itself
};

#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE None
#endif

constexpr bool mistake(Mistake m) { return m == Mistake::SHADELAB_MISTAKE; }

}  // namespace shadelab

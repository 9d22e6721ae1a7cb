// Framework internals: students need not read this.
// The phong pipeline's points and lines, rasterised on the CPU: the framework
// walks each line's one-pixel fragments (the diamond-exit rule) and splits a
// stippled line into its dashes as Mesa does; the student's EX1.9-EX1.11 say
// which pixels a point covers, which dashes are drawn and how wide a line is
// (docs/gl-numerics.md §8).
#pragma once

#include "shadelab/image.h"
#include "shadelab/module/ex01_table.h"
#include "shadelab/scene.h"

#include <functional>
#include <vector>

namespace shadelab::detail {

// A one-pixel line's fragment: its pixel and the line's minor coordinate (y
// for an x-major line) at the centre of the fragment's column (row).
struct LineFragment {
  int x = 0, y = 0;
  double minor = 0;
  double t = 0;  // where along the segment the column (row) centre is, for depth
};

// The fragments of the one-pixel segment a -> b in window coordinates by
// OpenGL's diamond-exit rule: pixel f is produced when the segment leaves the
// diamond |x - xf| + |y - yf| < 1/2 around f's centre.
std::vector<LineFragment> diamondExitFragments(Vec2 a, Vec2 b);

// The dashes of a stippled segment a -> b as parameter ranges [t0, t1], the way
// Mesa's draw module cuts them: the counter advances once per unit of the
// segment's major-axis length, and `draws(counter)` says whether that unit is
// on. `counter` carries on from segment to segment.
std::vector<std::pair<float, float>> stippleDashes(Vec2 a, Vec2 b, int& counter,
                                                   const std::function<bool(int)>& draws);

// Every object of a points-and-lines scene (usesPointsOrLines), in order, over
// the background, with GL's depth test (GL_LEQUAL).
Image rasterizePointsAndLines(const Scene& scene, const Ex01Table& ex);

}  // namespace shadelab::detail

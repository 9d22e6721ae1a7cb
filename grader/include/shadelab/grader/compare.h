// Image comparison on the 8-bit grid the framebuffer stores: a per-channel
// threshold and an allowed share of failing pixels (the scene's Tolerance).
#pragma once

#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <vector>

namespace shadelab::grader {

struct PixelDifference {
  int x = 0, y = 0;   // row 0 at the top
  int error = 0;      // max over channels of |actual - expected|, 8-bit steps
  Color4 actual{0}, expected{0};
};

struct Comparison {
  bool same_size = true;
  bool passed = false;
  int max_error = 0;            // 8-bit steps
  double rmse = 0;              // 8-bit steps, over all channels
  long failing_pixels = 0;      // pixels with error > threshold
  double failing_fraction = 0;
  std::vector<PixelDifference> worst;  // largest errors first, at most 10
};

Comparison compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance);

// |actual - expected| scaled by `gain`, opaque; for the report's difference view.
Image differenceImage(const Image& actual, const Image& expected, float gain = 8.0f);

}  // namespace shadelab::grader

// The pictures the viewer shows besides the render itself.
#pragma once

#include "shadelab/image.h"

#include <cstdint>
#include <vector>

namespace shadelab::viewer {

// 8-bit RGBA, row 0 at the top, as the window's textures take it.
struct Rgba8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
};

// GL's rounding (toUnorm8); alpha forced to 255 so the window shows exactly the
// color channels the grader compares, whatever the background's alpha.
Rgba8 toRgba8(const Image& image);

// The error of each pixel, max over channels of |actual - expected| on the 8-bit
// grid (what compareImages thresholds), as a heatmap:
//   0                  the expected image, dimmed to a quarter and gray (context)
//   1 .. threshold     blue (within tolerance)
//   above threshold    yellow at threshold + 1, through orange to red at 64 and above
// Sizes that differ give an all-red image of the expected's size.
Rgba8 errorHeatmap(const Image& actual, const Image& expected, int threshold);

// The heatmap's color for an error (for the legend).
void heatColor(int error, int threshold, std::uint8_t rgb[3]);

}  // namespace shadelab::viewer

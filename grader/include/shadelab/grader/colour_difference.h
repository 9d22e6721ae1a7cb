// Perceptual colour difference: CIEDE2000 (CIE 142-2001; the formulas as
// Sharma, Wu and Dalal 2005 state them) between images whose 8-bit values are
// sRGB-encoded, as the framebuffer's are shown. A difference of about 1 is the
// smallest a viewer sees side by side; 2-3 is clearly visible. docs/error-vs-time.md.
#pragma once

#include "shadelab/image.h"

#include <vector>

namespace shadelab::grader {

struct Lab {
  double l = 0, a = 0, b = 0;
};

// sRGB (IEC 61966-2-1, values in [0, 1]) to CIELAB under D65.
Lab labFromSrgb(double r, double g, double b);

double ciede2000(const Lab& first, const Lab& second);

// Over every pixel (alpha ignored) of two images of one size.
struct ColourDifference {
  double mean = 0, p95 = 0, max = 0;
};
ColourDifference colourDifference(const Image& actual, const Image& expected);

// CIEDE2000 per pixel, row 0 at the top (alpha ignored); and the mean, 95th
// percentile and maximum of any such list (all 0 when it is empty).
std::vector<double> pixelColourDifferences(const Image& actual, const Image& expected);
ColourDifference summarise(std::vector<double> differences);

}  // namespace shadelab::grader

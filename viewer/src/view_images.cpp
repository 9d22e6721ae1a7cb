#include "view_images.h"

#include <algorithm>
#include <cstdlib>

namespace shadelab::viewer {

Rgba8 toRgba8(const Image& image) {
  Rgba8 out{image.width, image.height, std::vector<std::uint8_t>(image.pixels.size())};
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    out.pixels[i] = (i % 4 == 3) ? 255 : toUnorm8(image.pixels[i]);
  return out;
}

void heatColor(int error, int threshold, std::uint8_t rgb[3]) {
  if (error <= 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
  } else if (error <= threshold) {
    rgb[0] = 40, rgb[1] = 90, rgb[2] = 255;
  } else {
    // yellow (255, 255, 0) at threshold + 1 to red (255, 0, 0) at 64 and above
    const float t = std::clamp(float(error - threshold - 1) / float(std::max(1, 63 - threshold)), 0.0f, 1.0f);
    rgb[0] = 255, rgb[1] = std::uint8_t(255 * (1 - t) + 0.5f), rgb[2] = 0;
  }
}

Rgba8 errorHeatmap(const Image& actual, const Image& expected, int threshold) {
  Rgba8 out{expected.width, expected.height,
            std::vector<std::uint8_t>(std::size_t(expected.width) * expected.height * 4, 255)};
  const bool same = actual.width == expected.width && actual.height == expected.height;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      std::uint8_t* o = &out.pixels[(std::size_t(y) * expected.width + x) * 4];
      const float* e = expected.at(x, y);
      if (!same) {
        o[0] = 255, o[1] = 0, o[2] = 0;
        continue;
      }
      const float* a = actual.at(x, y);
      int error = 0;
      for (int c = 0; c < 4; ++c) error = std::max(error, std::abs(int(toUnorm8(a[c])) - int(toUnorm8(e[c]))));
      if (error == 0) {
        const int gray = (int(toUnorm8(e[0])) * 77 + int(toUnorm8(e[1])) * 150 + int(toUnorm8(e[2])) * 29) >> 10;
        o[0] = o[1] = o[2] = std::uint8_t(gray);  // a quarter of the luminance
      } else {
        heatColor(error, threshold, o);
      }
    }
  return out;
}

}  // namespace shadelab::viewer

#include "shadelab/grader/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace shadelab::grader {

namespace {
int toByte(float v) { return toUnorm8(v); }
}  // namespace

Comparison compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance) {
  Comparison c;
  if (actual.width != expected.width || actual.height != expected.height) {
    c.same_size = false;
    return c;
  }
  double squares = 0;
  std::vector<PixelDifference> all_failing;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const float* a = actual.at(x, y);
      const float* e = expected.at(x, y);
      int error = 0;
      for (int ch = 0; ch < 4; ++ch) {
        const int d = std::abs(toByte(a[ch]) - toByte(e[ch]));
        squares += double(d) * d;
        error = std::max(error, d);
      }
      c.max_error = std::max(c.max_error, error);
      if (error > tolerance.channel_threshold) {
        ++c.failing_pixels;
        all_failing.push_back({x, y, error, actual.color(x, y), expected.color(x, y)});
      }
    }
  const double pixels = double(actual.width) * actual.height;
  c.rmse = std::sqrt(squares / (pixels * 4));
  c.failing_fraction = c.failing_pixels / pixels;
  c.passed = c.failing_fraction <= tolerance.max_failing_fraction;
  const std::size_t keep = std::min<std::size_t>(10, all_failing.size());
  std::partial_sort(all_failing.begin(), all_failing.begin() + keep, all_failing.end(),
                    [](const auto& p, const auto& q) { return p.error > q.error; });
  c.worst.assign(all_failing.begin(), all_failing.begin() + keep);
  return c;
}

Image differenceImage(const Image& actual, const Image& expected, float gain) {
  Image diff(expected.width, expected.height, {0, 0, 0, 1});
  if (actual.width != expected.width || actual.height != expected.height) return diff;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const float* a = actual.at(x, y);
      const float* e = expected.at(x, y);
      float* d = diff.at(x, y);
      for (int ch = 0; ch < 3; ++ch) d[ch] = std::min(1.0f, gain * std::fabs(a[ch] - e[ch]));
    }
  return diff;
}

}  // namespace shadelab::grader

// The materials practical's comparison (docs/grading.md, "Looks"): many
// different coefficients give a look, so the render is held to a perceptual
// bound, not to the target's exact pixels. CIEDE2000 over the object's pixels:
// those where either image is not the reference's most common pixel (the
// background; a pixel that is background in both differs by nothing).
#include "pixel_bytes.h"
#include "shadelab/grader/colour_difference.h"
#include "shadelab/grader/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab::grader {

namespace {

// Full credit within the bound, none at 1.5 times it: the wrong kind of
// material lies from 1.25 times the bound up (docs/grading.md, "Looks").
double creditFor(double value, double bound) { return std::clamp((1.5 * bound - value) / (0.5 * bound), 0.0, 1.0); }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

void comparePerceptually(const Image& actual, const Image& expected, const DeltaEBound& bound, Comparison& c) {
  c.perceptual = true;
  const int w = expected.width, h = expected.height;
  const auto a = detail::toBytes(actual), e = detail::toBytes(expected);
  const auto background = detail::mostCommonPixel(e);
  const auto isBackground = [&](const std::vector<std::uint8_t>& bytes, std::size_t i) {
    return std::equal(background.begin(), background.end(), bytes.begin() + long(i * 4));
  };
  const std::vector<double> all = pixelColourDifferences(actual, expected);
  std::vector<double> object;
  std::vector<PixelDifference> worst;
  c.error_map.assign(all.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (isBackground(a, i) && isBackground(e, i)) continue;
      // NaN cannot reach here from an 8-bit framebuffer; counted as the worst anyway.
      const double d = std::isfinite(all[i]) ? all[i] : 100.0;
      object.push_back(d);
      c.error_map[i] = std::uint8_t(std::min(255.0, std::round(4 * d)));
      if (d > bound.p95) {
        ++c.failing_pixels;
        worst.push_back({x, y, int(std::round(d)), int(std::round(d)), actual.color(x, y), expected.color(x, y)});
      }
    }
  c.object_pixels = long(object.size());
  const ColourDifference d = summarise(std::move(object));
  c.delta_e_mean = d.mean, c.delta_e_p95 = d.p95, c.delta_e_max = d.max;
  c.failing_fraction = c.object_pixels > 0 ? double(c.failing_pixels) / double(c.object_pixels) : 0;
  c.matched_max_error = int(std::round(d.max));
  c.matched_rmse = c.rmse;  // no position tolerance here: the plain RMSE (the report's error-against-time chart)

  const bool mean_ok = d.mean <= bound.mean, p95_ok = d.p95 <= bound.p95;
  c.passed = mean_ok && p95_ok;
  c.verdict = c.passed ? Verdict::Pass : Verdict::Fail;
  c.credit = c.passed ? 1 : std::min(creditFor(d.mean, bound.mean), creditFor(d.p95, bound.p95));
  c.reason = "CIEDE2000 over the object's " + std::to_string(c.object_pixels) + " pixels: mean " + number(d.mean) +
             (mean_ok ? " (within " : " (bound ") + number(bound.mean) + "), 95th percentile " + number(d.p95) +
             (p95_ok ? " (within " : " (bound ") + number(bound.p95) + ")";
  if (!c.passed)
    c.reason += c.credit > 0 ? "; partial credit " + number(100 * c.credit) + "% (none at 1.5 times the bound)"
                             : "; no credit at 1.5 times the bound or more";

  const std::size_t keep = std::min<std::size_t>(10, worst.size());
  std::partial_sort(worst.begin(), worst.begin() + long(keep), worst.end(),
                    [](const auto& p, const auto& q) { return p.error > q.error; });
  c.worst.assign(worst.begin(), worst.begin() + long(keep));
}

}  // namespace shadelab::grader

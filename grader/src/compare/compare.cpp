#include "shadelab/grader/compare.h"

#include "pixel_bytes.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <unordered_map>

namespace shadelab::grader {

const char* toString(Verdict verdict) {
  switch (verdict) {
    case Verdict::Pass: return "pass";
    case Verdict::Warn: return "warn";
    case Verdict::Fail: return "fail";
  }
  return "?";
}

namespace detail {

std::vector<std::uint8_t> toBytes(const Image& image) {
  std::vector<std::uint8_t> bytes(image.pixels.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = toUnorm8(image.pixels[i]);
  return bytes;
}

std::array<std::uint8_t, 4> mostCommonPixel(const std::vector<std::uint8_t>& rgba) {
  std::unordered_map<std::uint32_t, long> counts;
  std::uint32_t mode = 0;
  long mode_count = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
    std::uint32_t key = 0;
    for (int ch = 0; ch < 4; ++ch) key = key << 8 | rgba[i + ch];
    if (const long n = ++counts[key]; n > mode_count) mode_count = n, mode = key;
  }
  return {std::uint8_t(mode >> 24), std::uint8_t(mode >> 16), std::uint8_t(mode >> 8), std::uint8_t(mode)};
}

}  // namespace detail

namespace {

using detail::toBytes;

bool isFinite(const float* pixel) {
  return std::isfinite(pixel[0]) && std::isfinite(pixel[1]) && std::isfinite(pixel[2]) && std::isfinite(pixel[3]);
}

int pixelDistance(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(int(a[ch]) - int(b[ch])));
  return d;
}

// The smallest distance from `from`'s pixel (x, y) to a pixel of `to` within
// +-radius (clipped at the borders).
int nearestDistance(const std::vector<std::uint8_t>& from, const std::vector<std::uint8_t>& to, int w, int h,
                    int x, int y, int radius) {
  const std::uint8_t* p = &from[(std::size_t(y) * w + x) * 4];
  int best = pixelDistance(p, &to[(std::size_t(y) * w + x) * 4]);
  for (int qy = std::max(0, y - radius); qy <= std::min(h - 1, y + radius) && best > 0; ++qy)
    for (int qx = std::max(0, x - radius); qx <= std::min(w - 1, x + radius) && best > 0; ++qx)
      best = std::min(best, pixelDistance(p, &to[(std::size_t(qy) * w + qx) * 4]));
  return best;
}

// Share of the reference's pixels that its most common colour does not match
// within the threshold: what the best single-colour image would fail.
double constantImageFraction(const std::vector<std::uint8_t>& expected, int threshold) {
  const std::size_t pixels = expected.size() / 4;
  const auto colour = detail::mostCommonPixel(expected);
  long failing = 0;
  for (std::size_t i = 0; i < pixels; ++i) failing += pixelDistance(&expected[i * 4], colour.data()) > threshold;
  return double(failing) / double(pixels);
}

bool isSingleColour(const std::vector<std::uint8_t>& bytes) {
  for (std::size_t i = 4; i < bytes.size(); i += 4)
    if (!std::equal(bytes.begin(), bytes.begin() + 4, bytes.begin() + long(i))) return false;
  return true;
}

// Plain metrics from OpenImageIO's compare, on the images wrapped in place.
void plainMetrics(const Image& actual, const Image& expected, Comparison& c) {
  const OIIO::ImageSpec spec(actual.width, actual.height, 4, OIIO::TypeDesc::FLOAT);
  const OIIO::ImageBuf a(spec, const_cast<float*>(actual.pixels.data()));
  const OIIO::ImageBuf e(spec, const_cast<float*>(expected.pixels.data()));
  const auto r = OIIO::ImageBufAlgo::compare(a, e, 1.0f, 1.0f);
  c.max_error = std::round(r.maxerror * 255.0 * 1000) / 1000;  // the images hold k/255 exactly
  c.mean_error = r.meanerror * 255.0;
  c.rmse = r.rms_error * 255.0;
  c.psnr = r.rms_error > 0 ? 20.0 * std::log10(1.0 / r.rms_error) : std::numeric_limits<double>::infinity();
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g%%", 100 * fraction);
  return text;
}

void decide(const Tolerance& t, bool single_colour, bool reference_single_colour, Comparison& c) {
  const std::string steps = std::to_string(t.channel_threshold) + "/255";
  const std::string where = t.position_tolerance > 0 ? " even within +-" + std::to_string(t.position_tolerance) + " px" : "";
  char rmse[64];
  std::snprintf(rmse, sizeof rmse, "matched RMSE %.2f/255 (bound %.2f/255)", c.matched_rmse, t.max_rmse);
  const bool fraction_ok = c.failing_fraction <= t.max_failing_fraction;
  const bool rmse_ok = c.matched_rmse <= t.max_rmse;
  if (fraction_ok && rmse_ok) {
    c.credit = 1;
    c.passed = true;
    if (c.unmatched_in_place == 0) {
      c.verdict = Verdict::Pass;
      c.reason = "every pixel is within " + steps + " of the reference";
    } else {
      c.verdict = Verdict::Warn;
      c.reason = "accepted: " + std::to_string(c.unmatched_in_place) + " pixels differ by more than " + steps +
                 " in place; " + (c.failing_pixels == 0 ? "each matches a neighbour within +-" +
                                                              std::to_string(t.position_tolerance) + " px"
                                                        : std::to_string(c.failing_pixels) +
                                                              " are within the allowed " +
                                                              percent(t.max_failing_fraction));
    }
    return;
  }
  c.verdict = Verdict::Fail;
  c.zero_credit_at = std::min(t.zero_credit_fraction, c.constant_image_fraction / 2);
  double credit_fraction = 0;
  if (c.zero_credit_at > t.max_failing_fraction)
    credit_fraction = std::clamp((c.zero_credit_at - c.failing_fraction) / (c.zero_credit_at - t.max_failing_fraction),
                                 0.0, 1.0);
  const double credit_rmse = std::clamp((2 * t.max_rmse - c.matched_rmse) / t.max_rmse, 0.0, 1.0);
  c.credit = std::min(credit_fraction, credit_rmse);
  if (single_colour && !reference_single_colour) c.credit = 0;

  c.reason = std::to_string(c.failing_pixels) + " pixels (" + percent(c.failing_fraction) + ") differ by more than " +
             steps + where + " (allowed " + percent(t.max_failing_fraction) + "); max error " +
             std::to_string(c.matched_max_error) + "/255";
  if (!rmse_ok) c.reason += "; " + std::string(rmse);
  if (c.nonfinite_pixels > 0)
    c.reason += "; " + std::to_string(c.nonfinite_pixels) + " of them hold NaN or infinite values";
  if (single_colour && !reference_single_colour)
    c.reason += "; the image is a single colour: no credit";
  else if (c.credit > 0)
    c.reason += "; partial credit " + percent(c.credit) + " (none at " + percent(c.zero_credit_at) + " failing)";
}

}  // namespace

Comparison compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance,
                         const Image& envelope) {
  Comparison c;
  c.width = expected.width;
  c.height = expected.height;
  if (actual.width != expected.width || actual.height != expected.height || expected.empty()) {
    c.same_size = false;
    c.reason = "the image is " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
               ", the reference " + std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return c;
  }
  plainMetrics(actual, expected, c);
  if (tolerance.delta_e) {
    comparePerceptually(actual, expected, *tolerance.delta_e, c);
    return c;
  }
  const auto a = toBytes(actual), e = toBytes(expected);
  const int w = actual.width, h = actual.height, r = tolerance.position_tolerance;
  const bool enveloped = envelope.width == w && envelope.height == h;
  c.error_map.resize(std::size_t(w) * h);
  double squares = 0;
  std::vector<PixelDifference> failing;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      // NaN and infinity have no 8-bit value (toUnorm8 makes NaN 0, +inf 255):
      // such a pixel fails whatever the threshold, never matching a neighbour.
      const bool finite = isFinite(actual.at(x, y)) && isFinite(expected.at(x, y));
      const int in_place = finite ? pixelDistance(&a[i * 4], &e[i * 4]) : 255;
      const int slack = enveloped ? toUnorm8(envelope.at(x, y)[0]) : 0;
      c.stiff_pixels += slack > tolerance.channel_threshold;
      int error = in_place;
      if (!finite) {
        ++c.unmatched_in_place;
        ++c.nonfinite_pixels;
      } else {
        if (in_place > tolerance.channel_threshold + slack) {
          ++c.unmatched_in_place;
          if (r > 0) error = std::max(nearestDistance(a, e, w, h, x, y, r), nearestDistance(e, a, w, h, x, y, r));
        }
        error = std::max(0, error - slack);  // what lies beyond the envelope
      }
      c.error_map[i] = std::uint8_t(error);
      squares += double(error) * error;
      c.matched_max_error = std::max(c.matched_max_error, error);
      if (error > tolerance.channel_threshold || !finite) {
        ++c.failing_pixels;
        c.failing_stiff_pixels += slack > tolerance.channel_threshold;
        failing.push_back({x, y, error, in_place, actual.color(x, y), expected.color(x, y)});
      }
    }
  const double pixels = double(w) * h;
  c.matched_rmse = std::sqrt(squares / pixels);
  c.failing_fraction = c.failing_pixels / pixels;
  c.constant_image_fraction = constantImageFraction(e, tolerance.channel_threshold);
  decide(tolerance, isSingleColour(a), isSingleColour(e), c);
  if (!c.passed && c.failing_stiff_pixels > 0)
    c.reason += c.failing_stiff_pixels == c.failing_pixels
                    ? "; all of them where the scene is stiff (wide envelope): look at those pixels first"
                    : "; " + std::to_string(c.failing_stiff_pixels) + " of them where the scene is stiff";

  const std::size_t keep = std::min<std::size_t>(10, failing.size());
  std::partial_sort(failing.begin(), failing.begin() + long(keep), failing.end(), [](const auto& p, const auto& q) {
    return p.error != q.error ? p.error > q.error : (p.y != q.y ? p.y < q.y : p.x < q.x);
  });
  c.worst.assign(failing.begin(), failing.begin() + long(keep));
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

Image heatmapImage(const Comparison& comparison, int full_scale) {
  const int w = comparison.width, h = comparison.height;
  Image heat(w, h, {0, 0, 0, 1});
  if (comparison.error_map.empty()) return heat;
  OIIO::ImageBuf error(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
  std::vector<float> scaled(comparison.error_map.size());
  for (std::size_t i = 0; i < scaled.size(); ++i)
    scaled[i] = std::min(1.0f, float(comparison.error_map[i]) / float(full_scale));
  error.set_pixels(error.roi(), OIIO::TypeDesc::FLOAT, scaled.data());
  const OIIO::ImageBuf coloured = OIIO::ImageBufAlgo::color_map(error, 0, "inferno");
  std::vector<float> rgb(std::size_t(w) * h * 3);
  coloured.get_pixels(coloured.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i)
    for (int ch = 0; ch < 3; ++ch) heat.pixels[i * 4 + ch] = rgb[i * 3 + ch];
  return heat;
}

}  // namespace shadelab::grader

// Image comparison on the 8-bit grid the framebuffer stores, with the scene's
// Tolerance (docs/grading.md): a per-channel threshold, a +-N px position
// tolerance checked in both directions (dEQP's position-deviation compare), an
// allowed share of failing pixels, an RMSE bound, and partial credit measured
// against the best constant image, so a blank or flat image scores 0.
#pragma once

#include "shadelab/image.h"
#include "shadelab/grader/tolerance.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab::grader {

enum class Verdict {
  Pass,  // within the tolerance at every pixel's own position
  Warn,  // accepted (full credit), but only thanks to the position tolerance or the failing allowance
  Fail,
};
const char* toString(Verdict verdict);

struct PixelDifference {
  int x = 0, y = 0;   // row 0 at the top
  int error = 0;      // matched error: the smallest difference within the neighbourhood, 8-bit steps
  int raw_error = 0;  // max over channels of |actual - expected| at (x, y)
  Color4 actual{0}, expected{0};
};

struct Comparison {
  bool same_size = true;
  int width = 0, height = 0;
  Verdict verdict = Verdict::Fail;
  bool passed = false;  // accepted: pass or warn
  double credit = 0;  // share of the points, [0, 1]
  std::string reason; // the verdict in words

  // Plain per-channel metrics (OpenImageIO's compare), in 8-bit steps.
  double max_error = 0, mean_error = 0, rmse = 0, psnr = 0;
  // After the position tolerance: per pixel, the smaller difference to a
  // neighbour, the larger of the two directions.
  int matched_max_error = 0;
  double matched_rmse = 0;
  long failing_pixels = 0;  // matched error above the threshold
  double failing_fraction = 0;
  long unmatched_in_place = 0;      // above the threshold at their own position (before the neighbourhood)
  long nonfinite_pixels = 0;        // NaN or infinite in either image: always failing
  long stiff_pixels = 0;            // pixels where the envelope allows more than the threshold
  long failing_stiff_pixels = 0;    // failing pixels among them
  double constant_image_fraction = 0;  // failing share of the best single-colour image (the baseline)
  double zero_credit_at = 0;           // the failing share that earns no credit, after the baseline
  std::vector<PixelDifference> worst;  // largest matched errors first, at most 10
  std::vector<std::uint8_t> error_map; // matched error per pixel, row 0 at the top (for the heatmap)
  // A perceptual comparison (Tolerance::delta_e): CIEDE2000 over the object's
  // pixels; error_map then holds 4 x the difference, worst[].error the rounded one.
  bool perceptual = false;
  long object_pixels = 0;
  double delta_e_mean = 0, delta_e_p95 = 0, delta_e_max = 0;

};

// `envelope` (envelope.h; empty: none) widens the threshold per pixel by its
// slack: a pixel fails only when its error exceeds threshold + slack, and the
// error counted (map, RMSE, worst pixels) is what lies beyond the slack.
Comparison compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance,
                         const Image& envelope = Image());

// The perceptual comparison compareImages makes when tolerance.delta_e is set
// (perceptual_compare.cpp): `c` already holds the size and plain metrics.
void comparePerceptually(const Image& actual, const Image& expected, const DeltaEBound& bound, Comparison& c);

// |actual - expected| scaled by `gain`, opaque; the report's difference view.
Image differenceImage(const Image& actual, const Image& expected, float gain = 8.0f);

// The matched error as a colour map (OpenImageIO's "inferno"), 0 black to
// `full_scale` steps and above bright yellow; the report's heatmap view.
Image heatmapImage(const Comparison& comparison, int full_scale = 32);

}  // namespace shadelab::grader

// The comparison model (docs/grading.md) on real references and on images
// built to sit exactly at its limits.
#include "shadelab/grader/compare.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace shadelab;
using namespace shadelab::grader;

namespace {

Image reference(const std::string& file) {
  return readImage(std::string(SHADELAB_SOURCE_ROOT) + "/exercises/" + file);
}

Image filled(const Image& like, Color4 c) { return Image(like.width, like.height, c); }

Color4 meanColour(const Image& image) {
  double sum[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < image.pixels.size(); ++i) sum[i % 4] += image.pixels[i];
  const double n = double(image.width) * image.height;
  return {float(sum[0] / n), float(sum[1] / n), float(sum[2] / n), float(sum[3] / n)};
}

Image shifted(const Image& image, int dx, int dy) {
  Image out = image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int sx = std::clamp(x - dx, 0, image.width - 1), sy = std::clamp(y - dy, 0, image.height - 1);
      out.set(x, y, image.color(sx, sy));
    }
  return out;
}

// `count` pixels of a row-major walk over the image set to the colour's inverse.
Image withWrongPixels(const Image& image, long count, int stride = 7) {
  Image out = image;
  long done = 0;
  for (long i = 0; done < count; i += stride, ++done) {
    const int x = int(i % image.width), y = int(i / image.width) % image.height;
    const Color4 c = image.color(x, y);
    out.set(x, y, {1 - c.r, 1 - c.g, 1 - c.b, c.a});
  }
  return out;
}

const char* kLit = "02_lighting/refs/lecture_example_phong.png";
const char* kTextured = "03_texture/refs/magnify_nearest_gl.png";  // hard texel edges

}  // namespace

TEST(Compare, IdenticalImagesPassWithFullCredit) {
  const Image ref = reference(kLit);
  const Comparison c = compareImages(ref, ref, Tolerance{});
  EXPECT_EQ(c.verdict, Verdict::Pass);
  EXPECT_EQ(c.credit, 1);
  EXPECT_EQ(c.max_error, 0);
  EXPECT_EQ(c.failing_pixels, 0);
  EXPECT_TRUE(std::isinf(c.psnr));
}

TEST(Compare, BlankImageScoresZero) {
  const Image ref = reference(kLit);
  const Comparison c = compareImages(filled(ref, {0, 0, 0, 1}), ref, Tolerance{});
  EXPECT_EQ(c.verdict, Verdict::Fail);
  EXPECT_EQ(c.credit, 0) << c.reason;
}

TEST(Compare, ConstantMeanColourScoresZero) {
  for (const char* file : {kLit, kTextured}) {
    const Image ref = reference(file);
    const Comparison c = compareImages(filled(ref, meanColour(ref)), ref, Tolerance{});
    EXPECT_EQ(c.verdict, Verdict::Fail) << file;
    EXPECT_EQ(c.credit, 0) << file << ": " << c.reason;
  }
}

TEST(Compare, BackgroundOnlyImageScoresZeroEvenWhenTheObjectIsSmall) {
  // A render that draws nothing matches the background everywhere but on the
  // object: with a loose zero-credit share it must still earn nothing, because
  // a single-colour image is the baseline partial credit is measured from.
  const Image ref = reference(kLit);
  Tolerance loose;
  loose.zero_credit_fraction = 1;
  const Color4 background = ref.color(0, 0);
  const Comparison c = compareImages(filled(ref, background), ref, loose);
  EXPECT_GT(c.constant_image_fraction, 0.05) << "the sphere covers a good part of the image";
  EXPECT_EQ(c.credit, 0) << c.reason;
}

TEST(Compare, OnePixelShiftIsAcceptedWithFullCredit) {
  for (const char* file : {kLit, kTextured})
    for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}, {-1, 0}, {1, -1}}) {
      const Image ref = reference(file);
      const Comparison c = compareImages(shifted(ref, dx, dy), ref, Tolerance{});
      EXPECT_TRUE(c.passed) << file << " shifted by " << dx << "," << dy << ": " << c.reason;
      EXPECT_EQ(c.credit, 1);
      EXPECT_EQ(c.verdict, Verdict::Warn) << "accepted thanks to the position tolerance, and says so";
      EXPECT_GT(c.unmatched_in_place, 0);
    }
}

TEST(Compare, TwoPixelShiftFailsTheHardEdges) {
  const Image ref = reference(kTextured);
  const Comparison c = compareImages(shifted(ref, 2, 0), ref, Tolerance{});
  EXPECT_EQ(c.verdict, Verdict::Fail) << c.reason;
}

TEST(Compare, WithoutPositionToleranceAOnePixelShiftFails) {
  const Image ref = reference(kTextured);
  Tolerance exact;
  exact.position_tolerance = 0;
  EXPECT_EQ(compareImages(shifted(ref, 1, 0), ref, exact).verdict, Verdict::Fail);
}

TEST(Compare, PositionToleranceIsCheckedInBothDirections) {
  // A thin line missing from the actual image: every actual pixel finds a
  // matching neighbour in the reference (the background around the line), but
  // the line's pixels find none in the actual image. Only the second direction
  // catches it.
  Image ref(32, 32, {0, 0, 0, 1});
  for (int x = 0; x < 32; ++x) ref.set(x, 16, {1, 1, 1, 1});
  const Image blank(32, 32, {0, 0, 0, 1});
  const Comparison c = compareImages(blank, ref, Tolerance{});
  EXPECT_EQ(c.failing_pixels, 32);
  EXPECT_EQ(c.verdict, Verdict::Fail);
}

TEST(Compare, ChannelThresholdIsInclusive) {
  const Image ref = reference(kLit);
  Image off = ref;
  for (std::size_t i = 0; i < off.pixels.size(); i += 4) off.pixels[i] = std::min(1.0f, off.pixels[i] + 1.0f / 255);
  Tolerance t;
  t.channel_threshold = 1;
  EXPECT_EQ(compareImages(off, ref, t).verdict, Verdict::Pass) << "1/255 is within a threshold of 1";
  t.channel_threshold = 0;
  t.position_tolerance = 0;
  EXPECT_EQ(compareImages(off, ref, t).verdict, Verdict::Fail);
}

TEST(Compare, FailingAllowanceGivesWarnNotPass) {
  const Image ref = reference(kLit);
  const long pixels = long(ref.width) * ref.height;
  Tolerance t;
  t.max_failing_fraction = 0.001;
  t.max_rmse = 9;
  const Comparison within = compareImages(withWrongPixels(ref, pixels / 1000), ref, t);
  EXPECT_EQ(within.verdict, Verdict::Warn) << within.reason;
  EXPECT_EQ(within.credit, 1);
  const Comparison over = compareImages(withWrongPixels(ref, pixels / 1000 + 2), ref, t);
  EXPECT_EQ(over.verdict, Verdict::Fail) << over.reason;
  EXPECT_GT(over.credit, 0.9) << "just over the allowance keeps nearly all the credit";
}

TEST(Compare, PartialCreditFallsLinearlyToTheZeroShare) {
  const Image ref = reference(kLit);
  const long pixels = long(ref.width) * ref.height;
  Tolerance t;
  t.zero_credit_fraction = 0.02;
  t.max_rmse = 255;  // isolate the failing-share formula
  // No credit at or beyond the zero share; half at half way.
  const Comparison half = compareImages(withWrongPixels(ref, pixels / 100, 3), ref, t);
  EXPECT_NEAR(half.failing_fraction, 0.01, 1e-4);
  EXPECT_NEAR(half.credit, 0.5, 0.01) << half.reason;
  const Comparison none = compareImages(withWrongPixels(ref, pixels / 50 + 1, 3), ref, t);
  EXPECT_EQ(none.credit, 0) << none.reason;
}

TEST(Compare, RmseBoundFailsAnImageWhosePixelsAreEachJustOverTheThreshold) {
  // Every pixel off by the threshold + 1 in one channel would fail the share
  // anyway; a loose threshold shows the RMSE bound on its own.
  const Image ref = reference(kLit);
  Image off = ref;
  for (std::size_t i = 1; i < off.pixels.size(); i += 4) off.pixels[i] = off.pixels[i] > 0.5f ? off.pixels[i] - 0.04f : off.pixels[i] + 0.04f;
  Tolerance t;
  t.channel_threshold = 12;  // 10/255 differences pass the threshold
  t.max_rmse = 3;
  const Comparison c = compareImages(off, ref, t);
  EXPECT_EQ(c.failing_pixels, 0);
  EXPECT_EQ(c.verdict, Verdict::Fail) << c.reason;
  EXPECT_NE(c.reason.find("RMSE"), std::string::npos) << c.reason;
}

TEST(Compare, WrongSizeFailsAndSaysBothSizes) {
  const Image ref = reference(kLit);
  const Comparison c = compareImages(Image(10, 20), ref, Tolerance{});
  EXPECT_FALSE(c.same_size);
  EXPECT_EQ(c.credit, 0);
  EXPECT_NE(c.reason.find("10x20"), std::string::npos) << c.reason;
}

TEST(Compare, WorstPixelsAreTheLargestMatchedErrorsWithCoordinates) {
  Image ref(16, 16, {0.5f, 0.5f, 0.5f, 1});
  Image actual = ref;
  actual.set(3, 4, {1, 0.5f, 0.5f, 1});
  actual.set(10, 12, {0.7f, 0.5f, 0.5f, 1});
  const Comparison c = compareImages(actual, ref, Tolerance{});
  ASSERT_EQ(c.worst.size(), 2u);
  EXPECT_EQ(c.worst[0].x, 3);
  EXPECT_EQ(c.worst[0].y, 4);
  EXPECT_EQ(c.worst[0].error, 127);
  EXPECT_EQ(c.worst[1].x, 10);
  EXPECT_FLOAT_EQ(c.worst[0].expected.r, 0.5f);
}

TEST(Compare, PlainMetricsComeFromOpenImageIO) {
  Image ref(8, 8, {0, 0, 0, 1});
  Image actual = ref;
  actual.set(0, 0, {51.0f / 255, 0, 0, 1});
  const Comparison c = compareImages(actual, ref, Tolerance{});
  EXPECT_NEAR(c.max_error, 51, 1e-3);
  EXPECT_NEAR(c.mean_error, 51.0 / 256, 1e-3);          // one channel of 64 pixels x 4
  EXPECT_NEAR(c.rmse, std::sqrt(51.0 * 51 / 256), 1e-3);
  EXPECT_NEAR(c.psnr, 20 * std::log10(255 / c.rmse), 1e-3);
}

TEST(Compare, HeatmapIsBlackWhereImagesAgreeAndBrightWhereTheyDiffer) {
  Image ref(16, 16, {0.5f, 0.5f, 0.5f, 1});
  Image actual = ref;
  actual.set(8, 8, {1, 0.5f, 0.5f, 1});
  const Image heat = heatmapImage(compareImages(actual, ref, Tolerance{}));
  EXPECT_LT(heat.color(0, 0).r + heat.color(0, 0).g, 0.05f);
  EXPECT_GT(heat.color(8, 8).r + heat.color(8, 8).g, 1.5f) << "inferno's top end is bright yellow";
}

TEST(Compare, NanOrInfinityFailsEvenAgainstItself) {
  // toUnorm8 turns NaN into 0 and +inf into 255, so these pixels used to pass
  // whenever both images held the same value, or the reference was black/white.
  const float nan = std::nanf(""), inf = INFINITY;
  Image image(32, 32, {0.5f, 0.5f, 0.5f, 1});
  image.set(3, 4, {nan, 0.5f, 0.5f, 1});
  image.set(20, 9, {0.5f, inf, 0.5f, 1});
  image.set(7, 30, {0.5f, 0.5f, 0.5f, -inf});
  const Comparison self = compareImages(image, image, Tolerance{});
  EXPECT_EQ(self.verdict, Verdict::Fail) << self.reason;
  EXPECT_EQ(self.failing_pixels, 3);
  EXPECT_EQ(self.nonfinite_pixels, 3);
  EXPECT_NE(self.reason.find("3 of them hold NaN or infinite values"), std::string::npos) << self.reason;
  ASSERT_EQ(self.worst.size(), 3u);
  EXPECT_EQ(self.worst[0].error, 255);

  // NaN in the image only, against a reference whose pixel is black (NaN -> 0):
  Image black(32, 32, {0, 0, 0, 1}), with_nan = black;
  with_nan.set(0, 0, {nan, nan, nan, nan});
  Tolerance lenient;
  lenient.channel_threshold = 255;  // accepts any 8-bit difference, never a NaN
  const Comparison one = compareImages(with_nan, black, lenient);
  EXPECT_EQ(one.failing_pixels, 1);
  EXPECT_EQ(one.worst.at(0).x, 0);
  // ... and in the reference only (+inf -> 255 against white).
  Image white(32, 32, {1, 1, 1, 1}), inf_ref = white;
  inf_ref.set(31, 31, {inf, 1, 1, 1});
  EXPECT_EQ(compareImages(white, inf_ref, Tolerance{}).failing_pixels, 1);
  EXPECT_EQ(compareImages(white, white, Tolerance{}).failing_pixels, 0);
}

// CIEDE2000 against the published test pairs (Sharma, Wu and Dalal 2005,
// table 1), and sRGB to CIELAB at its anchors.
#include "shadelab/grader/colour_difference.h"

#include <gtest/gtest.h>

using namespace shadelab;
using namespace shadelab::grader;

TEST(ColourDifference, MatchesThePublishedCiede2000Pairs) {
  struct Pair {
    Lab first, second;
    double expected;
  };
  const Pair pairs[] = {
      {{50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
      {{50.0, 3.1571, -77.2803}, {50.0, 0.0, -82.7485}, 2.8615},
      {{50.0, 2.8361, -74.0200}, {50.0, 0.0, -82.7485}, 3.4412},
      {{50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},  // one achromatic colour: hue 0 by convention
      {{50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
      {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
  };
  for (const auto& p : pairs) {
    EXPECT_NEAR(ciede2000(p.first, p.second), p.expected, 5e-5);
    EXPECT_NEAR(ciede2000(p.second, p.first), p.expected, 5e-5) << "symmetric";
  }
  EXPECT_EQ(ciede2000({40, 10, -20}, {40, 10, -20}), 0);
}

TEST(ColourDifference, SrgbAnchorsLandWhereCielabPutsThem) {
  const Lab white = labFromSrgb(1, 1, 1), black = labFromSrgb(0, 0, 0), red = labFromSrgb(1, 0, 0);
  EXPECT_NEAR(white.l, 100, 1e-3);
  EXPECT_NEAR(white.a, 0, 1e-3);
  EXPECT_NEAR(white.b, 0, 1e-3);
  EXPECT_NEAR(black.l, 0, 1e-9);
  EXPECT_NEAR(red.l, 53.24, 0.01);  // the usual figures for sRGB red
  EXPECT_NEAR(red.a, 80.09, 0.02);
  EXPECT_NEAR(red.b, 67.20, 0.02);
  const Lab beyond = labFromSrgb(2, -1, 0.5), clamped = labFromSrgb(1, 0, 0.5);
  EXPECT_EQ(beyond.l, clamped.l) << "values outside [0, 1] are clamped as a display would";
}

TEST(ColourDifference, ImagesGiveMeanPercentileAndMax) {
  Image a(10, 10, {0.5f, 0.5f, 0.5f, 1}), b = a;
  EXPECT_EQ(colourDifference(a, b).max, 0);
  for (int x = 0; x < 10; ++x) b.set(x, 0, {0.6f, 0.5f, 0.5f, 1});  // one row of ten differs
  const ColourDifference d = colourDifference(a, b);
  const double one = ciede2000(labFromSrgb(0.5f, 0.5f, 0.5f), labFromSrgb(0.6f, 0.5f, 0.5f));  // the stored floats
  EXPECT_NEAR(d.mean, one / 10, 1e-9);
  EXPECT_NEAR(d.max, one, 1e-9);
  EXPECT_EQ(d.p95, one) << "10% of the pixels differ, so the 95th percentile is one of them";
  EXPECT_THROW(colourDifference(a, Image(5, 5)), std::invalid_argument);
}

// EX1.9 pointSquare: the pixels a non-antialiased point of size s covers.
// Expected blocks are worked out here from the contract (OpenGL 2.1, 3.3).
#include <gtest/gtest.h>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

std::string str(const ex01::PixelRect& r) {
  return "[" + std::to_string(r.x0) + ", " + std::to_string(r.x1) + ") x [" + std::to_string(r.y0) + ", " +
         std::to_string(r.y1) + ")";
}

void expectSquare(const Ex01Table& ex01, Vec2 at, float size, ex01::PixelRect expected, const std::string& why) {
  const ex01::PixelRect got = ex01.pointSquare(at, size);
  EXPECT_TRUE(got.x0 == expected.x0 && got.x1 == expected.x1 && got.y0 == expected.y0 && got.y1 == expected.y1)
      << "pointSquare((" << at.x << ", " << at.y << "), " << size << ") = " << str(got) << ", expected "
      << str(expected) << ": " << why;
}

EX01_TEST(EX1_9_pointSquare, SizeOneIsThePixelHoldingThePoint) {
  expectSquare(ex01, {10.5f, 7.5f}, 1, {10, 7, 11, 8}, "a pixel's centre");
  expectSquare(ex01, {10.01f, 7.99f}, 1, {10, 7, 11, 8}, "anywhere inside pixel (10, 7)");
  expectSquare(ex01, {10.0f, 8.0f}, 1, {10, 8, 11, 9}, "a pixel's lower-left corner belongs to it");
}

EX01_TEST(EX1_9_pointSquare, OddSizesAreCentredOnThePointsPixel) {
  expectSquare(ex01, {10.5f, 10.25f}, 3, {9, 9, 12, 12}, "3 x 3 around pixel (10, 10)");
  expectSquare(ex01, {10.9f, 10.1f}, 3, {9, 9, 12, 12}, "the same block anywhere in pixel (10, 10)");
  expectSquare(ex01, {0.2f, 0.7f}, 5, {-2, -2, 3, 3}, "at the image's corner the block reaches outside it");
}

EX01_TEST(EX1_9_pointSquare, EvenSizesAreCentredOnTheNearestPixelCorner) {
  expectSquare(ex01, {10.5f, 10.25f}, 2, {10, 9, 12, 11}, "corner (11, 10): x 10..11, y 9..10");
  expectSquare(ex01, {10.25f, 10.75f}, 2, {9, 10, 11, 12}, "corner (10, 11)");
  expectSquare(ex01, {10.25f, 10.125f}, 4, {8, 8, 12, 12}, "corner (10, 10), two pixels each way");
  expectSquare(ex01, {10.75f, 10.375f}, 4, {9, 8, 13, 12}, "corner (11, 10)");
}

EX01_TEST(EX1_9_pointSquare, TheSizeIsRoundedAndAtLeastOne) {
  expectSquare(ex01, {10.5f, 10.5f}, 0.3f, {10, 10, 11, 11}, "0.3 rounds to 0, and a point is at least 1 pixel");
  expectSquare(ex01, {10.5f, 10.5f}, 1.4f, {10, 10, 11, 11}, "1.4 rounds to 1");
  expectSquare(ex01, {10.5f, 10.25f}, 3.6f, {9, 8, 13, 12}, "3.6 rounds to 4, an even size");
  expectSquare(ex01, {10.5f, 10.25f}, 2.49f, {10, 9, 12, 11}, "2.49 rounds to 2");
  expectSquare(ex01, {10.5f, 10.25f}, 2.51f, {9, 9, 12, 12}, "2.51 rounds to 3");
}

EX01_TEST(EX1_9_pointSquare, HalvesMayRoundEitherWay) {
  // GL 2.1 says "nearest integer" and no more; Mesa rounds 2.5 down.
  const ex01::PixelRect got = ex01.pointSquare({10.5f, 10.25f}, 2.5f);
  const bool two = got.x0 == 10 && got.x1 == 12 && got.y0 == 9 && got.y1 == 11;
  const bool three = got.x0 == 9 && got.x1 == 12 && got.y0 == 9 && got.y1 == 12;
  EXPECT_TRUE(two || three) << "pointSquare((10.5, 10.25), 2.5) = " << str(got)
                            << ": a 2 x 2 block [10, 12) x [9, 11) or a 3 x 3 one [9, 12) x [9, 12)";
}

EX01_TEST(EX1_9_pointSquare, LargeSizesAndNegativeCoordinates) {
  expectSquare(ex01, {100.5f, 50.5f}, 255, {-27, -77, 228, 178}, "llvmpipe's largest point, 255 pixels");
  expectSquare(ex01, {-3.5f, -0.25f}, 2, {-4, -1, -2, 1}, "left of and below the image: floor, not truncation");
  expectSquare(ex01, {4000.3f, 3000.6f}, 64, {3968, 2969, 4032, 3033}, "far from the origin");
}

}  // namespace
}  // namespace shadelab::color_test

// EX3.16 unpackRowStride and EX3.17 unpackPixels: where glTexImage2D finds each
// row of client pixels (GL 2.1 §3.6.2, "Unpacking"). Both are integer
// arithmetic and byte copies, so every check is exact.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// GL's formula for one-byte components (s = 1 < a): k = n l, rounded up to a.
int expectedStride(int width, int components, int alignment) {
  const long long k = static_cast<long long>(width) * components;
  return static_cast<int>((k + alignment - 1) / alignment * alignment);
}

EX03_TEST(EX3_16_unpackRowStride, TheContractsExamples) {
  struct Case {
    int width, components, alignment, stride;
  };
  for (const Case& c : {Case{5, 3, 4, 16}, Case{4, 3, 4, 12}, Case{5, 3, 1, 15}, Case{1, 3, 8, 8}, Case{3, 4, 8, 16},
                        Case{37, 3, 4, 112}, Case{37, 3, 2, 112}, Case{37, 3, 8, 112}, Case{38, 3, 8, 120}}) {
    const int got = ex03.unpackRowStride(c.width, c.components, c.alignment);
    EXPECT_EQ(got, c.stride) << "unpackRowStride(" << c.width << ", " << c.components << ", " << c.alignment
                             << ") returned " << got << ", expected " << c.stride
                             << " [width * components rounded UP to a multiple of alignment]";
  }
}

EX03_TEST(EX3_16_unpackRowStride, EveryWidthComponentCountAndAlignment) {
  int failures = 0;
  for (int alignment : {1, 2, 4, 8})
    for (int components = 1; components <= 4; ++components)
      for (int width = 1; width <= 200 && failures < 10; ++width) {
        const int got = ex03.unpackRowStride(width, components, alignment);
        const int want = expectedStride(width, components, alignment);
        if (got != want) ++failures;
        EXPECT_EQ(got, want) << "unpackRowStride(" << width << ", " << components << ", " << alignment << ")";
      }
}

EX03_TEST(EX3_16_unpackRowStride, WidestTextures) {
  // GL_MAX_TEXTURE_SIZE on llvmpipe is 16384: 65536 bytes a row at most, far from overflow.
  for (int width : {16383, 16384})
    for (int alignment : {1, 8})
      EXPECT_EQ(ex03.unpackRowStride(width, 3, alignment), expectedStride(width, 3, alignment))
          << "width " << width << ", alignment " << alignment;
}

// Client rows of `width` x `height` pixels, each byte a function of where it
// is, the padding filled with a byte no pixel has (0xEE), so reading padding
// or the wrong row gives a wrong texel.
PixelRows rowsOf(int width, int height, int components, int alignment) {
  PixelRows p;
  p.width = width, p.height = height, p.components = components, p.alignment = alignment;
  const int stride = expectedStride(width, components, alignment);
  p.bytes.assign(static_cast<std::size_t>(stride) * height, 0xEE);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      for (int c = 0; c < components; ++c)
        p.bytes[std::size_t(j) * stride + std::size_t(i) * components + c] =
            static_cast<std::uint8_t>((j * 37 + i * 11 + c * 3) % 200);
  return p;
}

void expectUnpacks(const Ex03Table& ex03, const PixelRows& p) {
  const std::string call = "unpackPixels(" + std::to_string(p.width) + "x" + std::to_string(p.height) + ", " +
                           std::to_string(p.components) + " components, alignment " + std::to_string(p.alignment) +
                           ")";
  const Texture8 t = ex03.unpackPixels(p);
  ASSERT_EQ(t.width, p.width) << call;
  ASSERT_EQ(t.height, p.height) << call;
  ASSERT_EQ(t.rgba.size(), std::size_t(p.width) * p.height * 4) << call << ": 4 bytes per texel";
  int failures = 0;
  for (int j = 0; j < p.height && failures < 5; ++j)
    for (int i = 0; i < p.width && failures < 5; ++i)
      for (int c = 0; c < 4; ++c) {
        const int want = c < p.components ? (j * 37 + i * 11 + c * 3) % 200 : 255;
        const int got = t.rgba[(std::size_t(j) * p.width + i) * 4 + c];
        if (got == want) continue;
        ++failures;
        ADD_FAILURE() << call << ": texel (" << i << ", " << j << ") component " << c << " is " << got
                      << ", expected " << want
                      << (got == 0xEE ? " [that is a padding byte: the row stride is off]"
                          : c == 3    ? " [an RGB pixel's alpha is 255]"
                                      : "");
      }
}

EX03_TEST(EX3_17_unpackPixels, TightlyPackedRgbOfOddWidth) { expectUnpacks(ex03, rowsOf(37, 5, 3, 1)); }

EX03_TEST(EX3_17_unpackPixels, PaddedRowsAtEveryAlignment) {
  for (int alignment : {2, 4, 8})
    for (int width : {1, 3, 5, 37}) expectUnpacks(ex03, rowsOf(width, 4, 3, alignment));
}

EX03_TEST(EX3_17_unpackPixels, RgbaRows) {
  for (int alignment : {1, 8}) expectUnpacks(ex03, rowsOf(5, 3, 4, alignment));  // 20 bytes, padded to 24 at 8
}

EX03_TEST(EX3_17_unpackPixels, OnePixelAndOneRow) {
  expectUnpacks(ex03, rowsOf(1, 1, 3, 8));
  expectUnpacks(ex03, rowsOf(1, 9, 3, 8));  // a column: each row is 3 bytes and 5 of padding
  expectUnpacks(ex03, rowsOf(64, 1, 3, 4));
}

}  // namespace
}  // namespace shadelab::texture_test

// EX1.10 stippleDraws and EX1.11 wideLineSpan: the two decisions a stippled,
// wide line makes per fragment. Expected values come from the contracts.
#include <gtest/gtest.h>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

void expectDraws(const Ex01Table& ex01, int factor, std::uint16_t pattern, int counter, bool expected,
                 const std::string& why) {
  const bool got = ex01.stippleDraws({factor, pattern}, counter);
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%04X", unsigned(pattern));
  EXPECT_EQ(got, expected) << "stippleDraws({factor " << factor << ", pattern " << hex << "}, " << counter
                           << ") = " << got << ": " << why;
}

EX01_TEST(EX1_10_stippleDraws, BitZeroComesFirst) {
  expectDraws(ex01, 1, 0x0001, 0, true, "bit 0 is the first fragment's");
  expectDraws(ex01, 1, 0x0001, 1, false, "bit 1 is clear");
  expectDraws(ex01, 1, 0x8000, 15, true, "bit 15 is the sixteenth fragment's");
  expectDraws(ex01, 1, 0x8000, 0, false, "the top bit is not the first: the pattern is read from bit 0");
}

EX01_TEST(EX1_10_stippleDraws, ThePatternRepeatsEverySixteen) {
  for (int counter = 0; counter < 64; ++counter)
    expectDraws(ex01, 1, 0x0F0F, counter, (counter % 8) < 4, "0x0F0F: four on, four off");
  expectDraws(ex01, 1, 0x0002, 16 * 1000 + 1, true, "counter 16001: bit 1 again");
}

EX01_TEST(EX1_10_stippleDraws, TheFactorStretchesEachBit) {
  for (int counter = 0; counter < 48; ++counter)
    expectDraws(ex01, 3, 0x00FF, counter, counter < 24, "factor 3: bits 0-7 last 24 fragments");
  expectDraws(ex01, 256, 0x0003, 511, true, "factor 256 (the largest): fragment 511 is bit 1");
  expectDraws(ex01, 256, 0x0003, 512, false, "fragment 512 is bit 2");
  expectDraws(ex01, 256, 0x8000, 256 * 16 - 1, true, "the last fragment of the longest period is bit 15");
}

EX01_TEST(EX1_10_stippleDraws, AllOnAndAllOff) {
  for (int counter : {0, 1, 7, 15, 16, 1 << 20})
    for (int factor : {1, 2, 255}) {
      expectDraws(ex01, factor, 0xFFFF, counter, true, "0xFFFF draws every fragment");
      expectDraws(ex01, factor, 0x0000, counter, false, "0x0000 draws none");
    }
}

std::string str(const ex01::PixelSpan& s) {
  return "{first " + std::to_string(s.first) + ", count " + std::to_string(s.count) + "}";
}

void expectSpan(const Ex01Table& ex01, float minor, float width, int first, int count, const std::string& why) {
  const ex01::PixelSpan got = ex01.wideLineSpan(minor, width);
  EXPECT_TRUE(got.first == first && got.count == count)
      << "wideLineSpan(" << minor << ", " << width << ") = " << str(got) << ", expected "
      << str({first, count}) << ": " << why;
}

EX01_TEST(EX1_11_wideLineSpan, WidthOneIsThePixelTheLinePassesThrough) {
  expectSpan(ex01, 4.5f, 1, 4, 1, "the line through row 4's centre");
  expectSpan(ex01, 4.99f, 1, 4, 1, "just below row 5");
  expectSpan(ex01, 5.0f, 1, 5, 1, "on row 5's lower edge: row 5");
  expectSpan(ex01, -0.25f, 1, -1, 1, "below the image: floor, not truncation");
}

EX01_TEST(EX1_11_wideLineSpan, OddWidthsAreCentredOnThatPixel) {
  expectSpan(ex01, 4.5f, 3, 3, 3, "rows 3, 4, 5");
  expectSpan(ex01, 4.9f, 5, 2, 5, "rows 2..6");
  expectSpan(ex01, 0.3f, 3, -1, 3, "reaching below the image");
}

EX01_TEST(EX1_11_wideLineSpan, EvenWidthsAreCentredOnTheNearestRowEdge) {
  expectSpan(ex01, 4.2f, 2, 3, 2, "floor(4.2 - 0.5) = 3: rows 3 and 4");
  expectSpan(ex01, 4.7f, 2, 4, 2, "floor(4.7 - 0.5) = 4: rows 4 and 5");
  expectSpan(ex01, 4.7f, 4, 3, 4, "floor(4.7 - 1.5) = 3: rows 3..6");
}

EX01_TEST(EX1_11_wideLineSpan, TheWidthIsRoundedAndAtLeastOne) {
  expectSpan(ex01, 4.5f, 0.2f, 4, 1, "0.2 rounds to 0: a line is at least 1 pixel wide");
  expectSpan(ex01, 4.5f, 2.6f, 3, 3, "2.6 rounds to 3");
  expectSpan(ex01, 4.5f, 3.4f, 3, 3, "3.4 rounds to 3");
  expectSpan(ex01, 100.5f, 255, -27, 255, "llvmpipe's widest line");
}

EX01_TEST(EX1_11_wideLineSpan, HalvesMayRoundEitherWay) {
  const ex01::PixelSpan got = ex01.wideLineSpan(4.7f, 2.5f);
  EXPECT_TRUE((got.first == 4 && got.count == 2) || (got.first == 3 && got.count == 3))
      << "wideLineSpan(4.7, 2.5) = " << str(got) << ": width 2 from row 4 or width 3 from row 3";
}

}  // namespace
}  // namespace shadelab::color_test

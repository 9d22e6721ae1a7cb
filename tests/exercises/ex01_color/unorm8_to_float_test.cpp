// EX1.6 unorm8ToFloat: b / 255.0f, bit for bit, and the round trip through EX1.5.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "color_support.h"

namespace shadelab::color_test {
namespace {

EX01_TEST(EX1_6_unorm8ToFloat, EveryByteIsBOver255) {
  for (int b = 0; b <= 255; ++b) {
    const float expected = static_cast<float>(b) / 255.0f;  // correctly rounded b / 255
    const float got = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(expected))
        << "unorm8ToFloat(" << b << ") returned " << str(got) << ", expected " << b
        << " / 255.0f = " << str(expected)
        << " (divide by 255.0f; multiplying by 1/255.0f rounds differently)";
  }
}

EX01_TEST(EX1_6_unorm8ToFloat, InUnitIntervalAndIncreasing) {
  float previous = -1.0f;
  for (int b = 0; b <= 255; ++b) {
    const float got = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    EXPECT_TRUE(got >= 0.0f && got <= 1.0f)
        << "unorm8ToFloat(" << b << ") = " << str(got) << " is not in [0, 1]";
    EXPECT_GT(got, previous) << "unorm8ToFloat(" << b << ") = " << str(got) << " is not above unorm8ToFloat("
                             << b - 1 << ") = " << str(previous);
    previous = got;
  }
  EXPECT_EQ(ex01.unorm8ToFloat(0), 0.0f) << "unorm8ToFloat(0), expected 0";
  EXPECT_FALSE(std::signbit(ex01.unorm8ToFloat(0))) << "unorm8ToFloat(0) returned -0.0, expected +0.0";
  EXPECT_EQ(ex01.unorm8ToFloat(255), 1.0f) << "unorm8ToFloat(255), expected exactly 1";
}

EX01_TEST(EX1_6_unorm8ToFloat, RoundTripThroughFloatToUnorm8) {
  for (int b = 0; b <= 255; ++b) {
    const float f = ex01.unorm8ToFloat(static_cast<std::uint8_t>(b));
    const int back = ex01.floatToUnorm8(f);
    EXPECT_EQ(back, b) << "floatToUnorm8(unorm8ToFloat(" << b << ") = " << str(f) << ") returned " << back
                       << ", expected " << b;
  }
}

}  // namespace
}  // namespace shadelab::color_test

// EX3.1 wrapIndex: Repeat, ClampToEdge, MirroredRepeat and ClampToBorder on texel indices.
#include <gtest/gtest.h>

#include <climits>
#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// The contract's formulas in 64-bit integers (i % n never overflows for n > 0).
long long floorMod(long long i, long long n) {
  const long long r = i % n;
  return r < 0 ? r + n : r;
}
int expectedWrap(long long i, int size, WrapMode mode) {
  const long long n = size;
  switch (mode) {
    case WrapMode::Repeat: return static_cast<int>(floorMod(i, n));
    case WrapMode::ClampToEdge: return i < 0 ? 0 : i >= n ? size - 1 : static_cast<int>(i);
    case WrapMode::MirroredRepeat: {
      const long long m = floorMod(i, 2 * n);
      return static_cast<int>(m < n ? m : 2 * n - 1 - m);
    }
    case WrapMode::ClampToBorder: return i < 0 || i >= n ? -1 : static_cast<int>(i);
  }
  return 0;
}

// Returns false (after one failure) when wrapIndex(i, size, mode) != expected.
bool checkWrap(const Ex03Table& ex03, long long i, int size, WrapMode mode, int expected, const std::string& why) {
  const int got = ex03.wrapIndex(i, size, mode);
  EXPECT_EQ(got, expected) << "wrapIndex(i = " << i << ", size = " << size << ", " << str(mode) << ") returned "
                           << got << ", expected " << expected << " [" << why << "]";
  return got == expected;
}

EX03_TEST(EX3_1_wrapIndex, HandPickedSize4) {
  struct Case {
    long long i;
    int repeat, edge, mirror, border;
  };
  // Mirrored: period 8, indices 0 1 2 3 | 3 2 1 0 | 0 1 2 3 ...
  const Case cases[] = {
      {0, 0, 0, 0, 0},   {3, 3, 3, 3, 3},   {4, 0, 3, 3, -1},  {5, 1, 3, 2, -1},  {7, 3, 3, 0, -1},
      {8, 0, 3, 0, -1},  {9, 1, 3, 1, -1},  {-1, 3, 0, 0, -1}, {-2, 2, 0, 1, -1}, {-4, 0, 0, 3, -1},
      {-5, 3, 0, 3, -1}, {-8, 0, 0, 0, -1}, {-9, 3, 0, 0, -1},
  };
  for (const Case& c : cases) {
    checkWrap(ex03, c.i, 4, WrapMode::Repeat, c.repeat, "i mod 4, non-negative (-1 -> 3, not -1)");
    checkWrap(ex03, c.i, 4, WrapMode::ClampToEdge, c.edge, "clamp to [0, 3]");
    checkWrap(ex03, c.i, 4, WrapMode::MirroredRepeat, c.mirror,
              "period 8, second half mirrored: 0 1 2 3 3 2 1 0");
    checkWrap(ex03, c.i, 4, WrapMode::ClampToBorder, c.border, "-1 (the border) outside [0, 4)");
  }
}

EX03_TEST(EX3_1_wrapIndex, EveryModeOverFivePeriods) {
  for (int size : {1, 2, 3, 4, 5, 7, 8, 64, 16384}) {
    for (WrapMode mode : kAllWraps) {
      // All calls at once (unit::callMany: one round trip through the proxy).
      std::vector<std::tuple<long long, int, WrapMode>> calls;
      for (long long i = -2LL * size - 1; i <= 3LL * size; ++i) calls.emplace_back(i, size, mode);
      const std::vector<int> got = unit::callMany(ex03.wrapIndex, calls);
      int failures = 0;
      for (std::size_t k = 0; k < calls.size() && failures < 5; ++k) {
        const long long i = std::get<0>(calls[k]);
        const int expected = expectedWrap(i, size, mode);
        EXPECT_EQ(got[k], expected) << "wrapIndex(i = " << i << ", size = " << size << ", " << str(mode)
                                    << ") returned " << got[k] << ", expected " << expected
                                    << " [i from -2 size - 1 to 3 size]";
        if (got[k] != expected) ++failures;
      }
    }
  }
}

EX03_TEST(EX3_1_wrapIndex, HugeIndices) {
  const long long p40 = 1LL << 40;
  const long long values[] = {p40,       -p40,      p40 + 1,   p40 - 1, -p40 + 1, -p40 - 1, 3 * p40 + 5,
                              -3 * p40 - 5, LLONG_MAX, LLONG_MIN, LLONG_MAX - 1, LLONG_MIN + 1};
  for (int size : {1, 2, 3, 4, 5, 7, 640, 16384})
    for (WrapMode mode : kAllWraps)
      for (long long i : values)
        checkWrap(ex03, i, size, mode, expectedWrap(i, size, mode),
                  "huge |i|: wrap in 64-bit integers, no overflow (e.g. 2^40 mod 3 = 1, -2^40 mod 3 = 2)");
}

EX03_TEST(EX3_1_wrapIndex, SizeOne) {
  for (long long i : {-1000001LL, -2LL, -1LL, 0LL, 1LL, 2LL, 999999LL}) {
    checkWrap(ex03, i, 1, WrapMode::Repeat, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::ClampToEdge, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::MirroredRepeat, 0, "a 1-texel side: always texel 0");
    checkWrap(ex03, i, 1, WrapMode::ClampToBorder, i == 0 ? 0 : -1, "a 1-texel side: texel 0 only at i = 0");
  }
}

}  // namespace
}  // namespace shadelab::texture_test

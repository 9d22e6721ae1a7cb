// EX3.8 scaleImage: gluScaleImage bit for bit, checked against the real GLU.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/gl_context.h"
#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// A w x h image whose four channels all hold values[k] at texel k.
Texture8 grayImage(int w, int h, const std::vector<int>& values) {
  Texture8 t{w, h, {}};
  for (int v : values)
    for (int c = 0; c < 4; ++c) t.rgba.push_back(static_cast<std::uint8_t>(v));
  return t;
}

Texture8 randomImage(int w, int h) {
  Texture8 t{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (auto& b : t.rgba) b = static_cast<std::uint8_t>(uniformInt(0, 255));
  return t;
}

std::string sizeStr(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The module's scaleImage must equal `expected` byte for byte; reports the
// first differing byte and how many differ.
void expectImage(const Texture8& got, const Texture8& expected, const std::string& call, const std::string& why) {
  ASSERT_TRUE(got.width == expected.width && got.height == expected.height &&
              got.rgba.size() == std::size_t(expected.width) * expected.height * 4)
      << call << " returned a " << sizeStr(got.width, got.height) << " image of " << got.rgba.size()
      << " bytes, expected " << sizeStr(expected.width, expected.height) << " and "
      << std::size_t(expected.width) * expected.height * 4 << " bytes [" << why << "]";
  std::size_t first = got.rgba.size(), count = 0;
  for (std::size_t k = 0; k < got.rgba.size(); ++k)
    if (got.rgba[k] != expected.rgba[k]) {
      if (count++ == 0) first = k;
    }
  if (count == 0) return;
  const std::size_t texel = first / 4;
  ADD_FAILURE() << call << ": " << count << " of " << got.rgba.size() << " bytes differ; the first at x = "
                << texel % std::size_t(expected.width) << ", y = " << texel / std::size_t(expected.width)
                << ", channel " << first % 4 << ": expected " << int(expected.rgba[first]) << ", got "
                << int(got.rgba[first]) << " [" << why << "]";
}

EX03_TEST(EX3_8_scaleImage, MeasuredExamples) {
  struct Case {
    Texture8 in;
    int w, h;
    std::vector<int> out;
    const char* why;
  };
  const Case cases[] = {
      {grayImage(2, 1, {0, 255}), 4, 1, {64, 64, 191, 191},
       "row [0, 255] 2 -> 4: a one-pixel box between texel centres, wrapping around (clamping would give 0, 64, "
       "191, 255)"},
      {grayImage(1, 2, {0, 255}), 1, 4, {64, 64, 191, 191}, "the same along t"},
      {grayImage(2, 2, {1, 2, 2, 2}), 1, 1, {1},
       "2x2 [1, 2, 2, 2] -> 1x1: the exact halving, (4 x 16-bit + 2) / 4 = 450, >> 8 = 1 (average 1.75)"},
      {grayImage(2, 1, {200, 201}), 1, 1, {201},
       "[200, 201] 2x1 -> 1x1: the box filter, (103057 + 0.5) / 2 = 51528, >> 8 = 201 (not 200)"},
      {grayImage(1, 2, {200, 201}), 1, 1, {201}, "[200, 201] 1x2 -> 1x1: 201"},
      {grayImage(3, 1, {100, 101, 101}), 1, 1, {101}, "[100, 101, 101] 3x1 -> 1x1: 101"},
  };
  for (const Case& c : cases) {
    const std::string call = "scaleImage(" + sizeStr(c.in.width, c.in.height) + " image, " + sizeStr(c.w, c.h) + ")";
    expectImage(ex03.scaleImage(c.in, c.w, c.h), grayImage(c.w, c.h, c.out), call, c.why);
  }
}

EX03_TEST(EX3_8_scaleImage, SameSizeIsTheIdentity) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{5, 3}, std::pair{16, 16}, std::pair{1, 9}}) {
    const Texture8 in = randomImage(w, h);
    expectImage(ex03.scaleImage(in, w, h), in, "scaleImage(" + sizeStr(w, h) + " random image, " + sizeStr(w, h) + ")",
                "the same size: each box is one whole input pixel, v 257 >> 8 = v");
  }
}

// Real GLU, through a GL context of the process's backend (GLU reads the pixel
// store modes with glGetIntegerv; its gl* bind to the library the backend
// loaded RTLD_GLOBAL, docs/architecture.md §2).
using GluScaleImage = GLint (*)(GLenum format, GLsizei w_in, GLsizei h_in, GLenum type_in, const void* data_in,
                                GLsizei w_out, GLsizei h_out, GLenum type_out, void* data_out);
struct Glu {
  std::unique_ptr<GlContext> context;
  GluScaleImage scaleImage = nullptr;
  std::string context_error;  // a GL context cannot be created: the test fails
  std::string missing;        // libGLU.so.1 cannot be loaded: the test is skipped
};

const Glu& glu() {
  static const Glu result = [] {
    Glu g;
    try {
      g.context = createHeadlessContext(requestedGlBackend());
    } catch (const std::exception& e) {
      g.context_error = e.what();
      return g;
    }
    g.context->gl().glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    g.context->gl().glPixelStorei(GL_PACK_ALIGNMENT, 1);
    void* library = dlopen("libGLU.so.1", RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* error = dlerror();
      g.missing = std::string("libGLU.so.1 cannot be loaded (") + (error ? error : "?") +
                  "); install it with: sudo apt-get install libglu1-mesa";
      return g;
    }
    g.scaleImage = reinterpret_cast<GluScaleImage>(dlsym(library, "gluScaleImage"));
    if (g.scaleImage == nullptr) g.missing = "libGLU.so.1 has no gluScaleImage";
    return g;
  }();
  return result;
}

Texture8 gluScale(const Texture8& in, int w, int h) {
  Texture8 out{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  const GLint error = glu().scaleImage(GL_RGBA, in.width, in.height, GL_UNSIGNED_BYTE, in.rgba.data(), w, h,
                                       GL_UNSIGNED_BYTE, out.rgba.data());
  EXPECT_EQ(error, 0) << "gluScaleImage(" << sizeStr(in.width, in.height) << " -> " << sizeStr(w, h)
                      << ") itself failed with GLU error " << error;
  return out;
}

// Compares the module with GLU on a random image for each size pair.
void expectLikeGlu(const Ex03Table& ex03, const std::vector<std::array<int, 4>>& pairs) {
  const Glu& g = glu();
  ASSERT_TRUE(g.context_error.empty()) << "no GL context for GLU: " << g.context_error;
  if (!g.missing.empty()) GTEST_SKIP() << g.missing;
  for (const auto& [w_in, h_in, w_out, h_out] : pairs) {
    const Texture8 in = randomImage(w_in, h_in);
    const Texture8 expected = gluScale(in, w_out, h_out);
    const std::string call = "scaleImage(" + sizeStr(w_in, h_in) + " random image, " + sizeStr(w_out, h_out) + ")";
    const char* why = w_in == 2 * w_out && h_in == 2 * h_out ? "gluScaleImage's exact 2x halving"
                      : w_in >= w_out && h_in >= h_out     ? "gluScaleImage's box filter (minifying)"
                      : w_in <= w_out && h_in <= h_out     ? "gluScaleImage's one-pixel box (magnifying, wrapping)"
                                                           : "gluScaleImage, minifying one side and magnifying the other";
    expectImage(ex03.scaleImage(in, w_out, h_out), expected, call, std::string(why) + ", bit for bit");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

EX03_TEST(EX3_8_scaleImage, MatchesGluOnListedSizes) {
  expectLikeGlu(ex03, {{1, 1, 4, 4},      {3, 5, 4, 4},     {5, 3, 4, 4},     {100, 60, 128, 64}, {64, 64, 32, 32},
                       {7, 7, 8, 8},      {640, 480, 512, 512}, {2, 2, 4, 4}, {255, 1, 256, 1},   {64, 32, 32, 16},
                       {64, 30, 32, 30},  {8, 8, 8, 8},     {4, 4, 1, 1},     {9, 9, 2, 2},       {1, 7, 3, 2},
                       {33, 17, 16, 64},  {1, 1, 1, 1},     {300, 1, 1, 300}, {256, 256, 3, 3},   {1, 1, 64, 64},
                       {2, 1, 1, 1},      {3, 1, 1, 1},     {2, 2, 1, 1},     {96, 12, 128, 16},  {768, 6, 1024, 8}});
}

EX03_TEST(EX3_8_scaleImage, MatchesGluOnRandomSizes) {
  std::vector<std::array<int, 4>> pairs;
  for (int n = 0; n < 60; ++n)
    pairs.push_back({uniformInt(1, 70), uniformInt(1, 70), uniformInt(1, 70), uniformInt(1, 70)});
  for (int n = 0; n < 10; ++n) {  // to the power of two gluBuild2DMipmaps would pick
    const int w = uniformInt(1, 300), h = uniformInt(1, 300);
    pairs.push_back({w, h, powerModel(w), powerModel(h)});
  }
  expectLikeGlu(ex03, pairs);
}

}  // namespace
}  // namespace shadelab::texture_test

// Internal to grader/src/compare/: an image as the framebuffer stores it (8 bits
// per channel, RGBA) and its most common pixel, shared by the per-channel
// comparison (compare.cpp) and the perceptual one (perceptual_compare.cpp).
#pragma once

#include "shadelab/image.h"

#include <array>
#include <cstdint>
#include <vector>

namespace shadelab::grader::detail {

std::vector<std::uint8_t> toBytes(const Image& image);

// The RGBA bytes of the most frequent pixel of `rgba` (4 bytes per pixel).
std::array<std::uint8_t, 4> mostCommonPixel(const std::vector<std::uint8_t>& rgba);

}  // namespace shadelab::grader::detail

// Framework internals: students need not read this.
// Texture images: generated ones (so scenes need no files), files through
// OpenImageIO, and the 8-bit <-> float conversions GL's storage implies.
#pragma once

#include "shadelab/api/texture_types.h"

#include <filesystem>
#include <string>

namespace shadelab::textures {

// squares x squares cells alternating `a` and `b`, starting with `a` at (0,0).
Texture8 checkerboard(int width, int height, int squares, Color4 a, Color4 b);
// A UV grid: red grows with s, green with t, blue 0.5; dark lines every
// width/cells texels; one white texel marks (0,0). Shows orientation and scale.
Texture8 uvGrid(int width, int height, int cells);
// A linear ramp from `from` at s = 0 to `to` at s = 1 (texel centres).
Texture8 gradient(int width, int height, Color4 from, Color4 to);
// Any image OpenImageIO reads. For a 2D texture the picture's top row becomes
// the last row (t = 1), so it appears upright on a quad whose t grows upward.
// A cube-map face keeps the file's row order: GL's face table runs t downward
// (tc = -y on the side faces), so row 0 is the top seen from inside the cube.
// Throws ImageError naming the file.
enum class RowOrder { Texture2D, CubeFace };
Texture8 load(const std::filesystem::path& file, RowOrder order = RowOrder::Texture2D);

// b / 255 per component.
Texture toFloat(const Texture8& image);
// round(255 c), clamped: what glTexImage2D of the float values would store.
Texture8 toUnorm8(const Texture& texture);

}  // namespace shadelab::textures

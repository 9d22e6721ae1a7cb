// Textures and sampler state as OpenGL 2.1 defines them. Students may read this.
#pragma once

#include "shadelab/api/types.h"

#include <cstdint>
#include <vector>

namespace shadelab {

enum class WrapMode { Repeat, ClampToEdge, MirroredRepeat, ClampToBorder };
enum class Filter { Nearest, Linear };
// The mipmap part of a minification filter: GL_NEAREST/GL_LINEAR have none;
// GL_<f>_MIPMAP_NEAREST picks one level; GL_<f>_MIPMAP_LINEAR blends two.
enum class MipFilter { None, Nearest, Linear };
// glTexEnv's GL_TEXTURE_ENV_MODE.
enum class EnvMode { Modulate, Replace, Decal };

// GL's defaults: MAG_FILTER LINEAR, MIN_FILTER NEAREST_MIPMAP_LINEAR, REPEAT, border (0,0,0,0).
struct SamplerState {
  Filter mag = Filter::Linear;
  Filter min = Filter::Nearest;
  MipFilter mip = MipFilter::Linear;
  WrapMode wrap_s = WrapMode::Repeat;
  WrapMode wrap_t = WrapMode::Repeat;
  Color4 border{0, 0, 0, 0};
};

// An 8-bit RGBA image exactly as glTexImage2D(GL_RGBA, GL_UNSIGNED_BYTE) reads
// it: 4 bytes per texel, row 0 first (row 0 is t = 0, the bottom of the picture).
struct Texture8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Pixels in client memory as glTexImage2D reads them with GL_UNSIGNED_BYTE
// (GL 2.1 §3.6.2, "Unpacking"): `components` bytes per pixel (3: GL_RGB,
// 4: GL_RGBA), rows from the bottom (row 0 is t = 0), and each row starts at
// a multiple of `alignment` bytes (1, 2, 4 or 8: how the rows were written,
// which GL_UNPACK_ALIGNMENT must repeat); the bytes between one row's last
// pixel and the next row's first are padding. `bytes` holds at least `height`
// such rows.
struct PixelRows {
  int width = 0, height = 0;
  int components = 3;
  int alignment = 4;
  std::vector<std::uint8_t> bytes;
};

// The same texels as floats in [0,1] (byte / 255), for sampling in C++.
// texel(i, j): column i (along s), row j (along t).
struct Texture {
  int width = 0, height = 0;
  std::vector<Color4> texels;
  const Color4& texel(int i, int j) const { return texels[static_cast<std::size_t>(j) * width + i]; }
};

// Texture coordinates GL generates per vertex (glTexGen's GL_TEXTURE_GEN_MODE)
// instead of taking them from glTexCoord: none, GL_SPHERE_MAP or GL_REFLECTION_MAP.
enum class TexGenMode { None, SphereMap, ReflectionMap };

// GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, in GL's order.
enum class CubeFace { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

}  // namespace shadelab

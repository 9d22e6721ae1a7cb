// Framework internals: students need not read this.
// Builds the texture a scene's object uses from its TextureSpec with the
// student's functions: rescaling to a power of two (EX3.7, EX3.8) and the mipmap
// chain (EX3.4), each level stored in 8 bits as GL stores it, or, for a texture
// with "upload", the student's unpacking of its client pixels (EX3.16, EX3.17).
// Both the gl and the phong pipeline use the same levels, so they sample the
// same texels.
#pragma once

#include "shadelab/implementation.h"
#include "shadelab/scene.h"

#include <array>
#include <vector>

namespace shadelab::detail {

struct PreparedTexture {
  std::vector<Texture8> levels8;  // what glTexImage2D receives, level by level
  std::vector<Texture> levels;    // the same texels as floats, for the C++ sampler
  SamplerState sampler;
  EnvMode env = EnvMode::Modulate;
};

PreparedTexture prepareTexture(const TextureSpec& spec, const Ex03Table& ex);

// The image of a texture with "upload" as client memory: its RGB or RGBA bytes,
// each row padded to the upload's alignment with bytes no picture has (so a
// wrong stride shows), and slack after the last row so that GL reading with
// any alignment up to 8 stays inside the buffer.
PixelRows packRows(const Texture8& image, const PixelUpload& upload);

// Eye-to-world direction of the view ray through NDC (x, y) on the far plane:
// what a cube-map background is looked up with.
Vec3 backgroundDirection(const Camera& camera, float x_ndc, float y_ndc);

}  // namespace shadelab::detail

// Framework internals: students need not read this.
#include "texture_setup.h"

#include "shadelab/student_error.h"
#include "shadelab/texture_images.h"

#include <cstdint>
#include <string>

namespace shadelab::detail {

namespace {
std::string size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
}  // namespace

PixelRows packRows(const Texture8& image, const PixelUpload& upload) {
  PixelRows rows;
  rows.width = image.width;
  rows.height = image.height;
  rows.components = upload.components;
  rows.alignment = upload.alignment;
  const auto stride = [&](int alignment) {
    return (std::size_t(image.width) * upload.components + alignment - 1) / alignment * alignment;
  };
  const std::size_t written = stride(upload.alignment);
  rows.bytes.assign(std::size_t(image.height) * stride(8) + 8, 0);
  for (int j = 0; j < image.height; ++j) {
    std::uint8_t* row = &rows.bytes[j * written];
    for (std::size_t b = std::size_t(image.width) * upload.components; b < written; ++b)
      row[b] = b % 2 ? 0xff : 0x00;  // padding: alternately black and full
    for (int i = 0; i < image.width; ++i)
      for (int c = 0; c < upload.components; ++c)
        row[std::size_t(i) * upload.components + c] = image.rgba[(std::size_t(j) * image.width + i) * 4 + c];
  }
  return rows;
}

namespace {

// The student's EX3.17 of the packed rows, checked for its size.
Texture8 unpacked(const TextureSpec& spec, const Ex03Table& ex) {
  const Texture8& image = spec.image;
  Texture8 t = ex.unpackPixels(packRows(image, *spec.upload));
  if (t.width != image.width || t.height != image.height || t.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw StudentError("EX3.17 unpackPixels", "made " + size(t.width, t.height) + " texels with " +
                                                  std::to_string(t.rgba.size()) + " bytes of " +
                                                  size(image.width, image.height) + " pixels; expected " +
                                                  std::to_string(std::size_t(image.width) * image.height * 4));
  return t;
}

}  // namespace

PreparedTexture prepareTexture(const TextureSpec& spec, const Ex03Table& ex) {
  PreparedTexture p;
  p.sampler = spec.sampler;
  p.env = spec.env;
  if (spec.upload) {
    p.levels8.push_back(unpacked(spec, ex));
    p.levels.push_back(textures::toFloat(p.levels8.back()));
    return p;
  }
  Texture8 base = spec.image;
  if (spec.rescale_to_power_of_two) {
    const int w = ex.nearestPowerOfTwo(base.width), h = ex.nearestPowerOfTwo(base.height);
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
      throw StudentError("EX3.7 nearestPowerOfTwo", "returned " + size(w, h) + " for " + size(base.width, base.height));
    if (w != base.width || h != base.height) {
      Texture8 scaled = ex.scaleImage(base, w, h);
      if (scaled.width != w || scaled.height != h || scaled.rgba.size() != std::size_t(w) * h * 4)
        throw StudentError("EX3.8 scaleImage", "was asked for " + size(w, h) + " and returned " +
                                                   size(scaled.width, scaled.height) + " with " +
                                                   std::to_string(scaled.rgba.size()) + " bytes");
      base = std::move(scaled);
    }
  }
  p.levels8.push_back(base);
  p.levels.push_back(textures::toFloat(base));
  while (spec.mipmaps && (p.levels.back().width > 1 || p.levels.back().height > 1)) {
    const Texture& above = p.levels.back();
    const Texture next = ex.halveTexture(above);
    const int w = std::max(1, above.width / 2), h = std::max(1, above.height / 2);
    if (next.width != w || next.height != h || next.texels.size() != std::size_t(w) * h)
      throw StudentError("EX3.4 halveTexture", "turned " + size(above.width, above.height) + " into " +
                                                   size(next.width, next.height) + "; expected " + size(w, h));
    p.levels8.push_back(textures::toUnorm8(next));  // GL keeps 8 bits per channel
    p.levels.push_back(textures::toFloat(p.levels8.back()));
  }
  return p;
}

Vec3 backgroundDirection(const Camera& camera, float x_ndc, float y_ndc) {
  const Vec4 eye = glm::inverse(camera.projectionMatrix()) * Vec4(x_ndc, y_ndc, 1, 1);
  return glm::inverse(Mat3(camera.viewMatrix())) * (Vec3(eye) / eye.w);
}

}  // namespace shadelab::detail

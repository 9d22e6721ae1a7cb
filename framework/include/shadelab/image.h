// Framework internals: students need not read this.
// A float RGBA image (row 0 at the top) and its file I/O through OpenImageIO.
#pragma once

#include "shadelab/api/types.h"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

struct Image {
  int width = 0, height = 0;
  std::vector<float> pixels;  // RGBA, row-major, 4 floats per pixel

  Image() = default;
  Image(int w, int h, Color4 fill = {0, 0, 0, 0});

  float* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  Color4 color(int x, int y) const { const float* p = at(x, y); return {p[0], p[1], p[2], p[3]}; }
  void set(int x, int y, Color4 c) { float* p = at(x, y); p[0] = c.r; p[1] = c.g; p[2] = c.b; p[3] = c.a; }
  bool empty() const { return width == 0 || height == 0; }
};

class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What readImage accepts, checked on the file's header before any pixel is
// allocated. The largest image shadelab renders or samples is 4096x4096 (a
// scene's size, a generated texture), 256 MiB as float RGBA; a file claiming
// more is refused rather than trusted with gigabytes.
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 1ll << 24;  // 16.7 Mpx, e.g. 4096x4096
inline constexpr int kMaxImageChannels = 16;

// Any format OpenImageIO reads (PNG, EXR, JPEG, BMP, TGA, ...); gray and RGB
// become RGBA (alpha 1). Only regular files within the bounds above. Throws
// ImageError naming the file.
Image readImage(const std::filesystem::path& file);

// String attributes stored in the file's metadata (PNG text chunks, EXR header).
using ImageMetadata = std::map<std::string, std::string>;
ImageMetadata readImageMetadata(const std::filesystem::path& file);

enum class PixelDepth { UInt8, UInt16, Float };

// Writes atomically (a temporary file renamed into place), so a crash never
// leaves a half-written image. UInt8 rounds like GL: round(255 * clamp(c, 0, 1)).
void writeImage(const std::filesystem::path& file, const Image& image,
                PixelDepth depth = PixelDepth::UInt8, const ImageMetadata& metadata = {});

// round(255 * clamp(c, 0, 1)), NaN -> 0: how GL stores a float in an 8-bit channel.
unsigned char toUnorm8(float c);
// Rounds every channel to the 8-bit grid, as writing and re-reading a PNG would.
void quantizeToUnorm8(Image& image);

}  // namespace shadelab

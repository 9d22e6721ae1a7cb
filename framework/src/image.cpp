// Framework internals: students need not read this.
#include "shadelab/image.h"

#include "shadelab/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace shadelab {

namespace OIIO = OIIO_NAMESPACE;

Image::Image(int w, int h, Color4 fill) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4) {
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = fill.r; pixels[i + 1] = fill.g; pixels[i + 2] = fill.b; pixels[i + 3] = fill.a;
  }
}

unsigned char toUnorm8(float c) {
  if (!(c > 0.0f)) return 0;  // also NaN
  if (c >= 1.0f) return 255;
  return static_cast<unsigned char>(std::lround(c * 255.0f));
}

void quantizeToUnorm8(Image& image) {
  for (float& v : image.pixels) v = toUnorm8(v) / 255.0f;
}

namespace {

// The header's promises, checked before a pixel is allocated: a 60-byte PNG
// can declare 60000 x 60000 pixels (57 GB as floats).
void checkImageSpec(const std::filesystem::path& file, const OIIO::ImageSpec& spec) {
  const std::string name = file.string();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw ImageError(name + ": image has no pixels");
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide ||
      std::int64_t(spec.width) * spec.height > kMaxImagePixels)
    throw ImageError(name + ": the image is " + size + " pixels; at most " + std::to_string(kMaxImageSide) +
                     " on a side and " + std::to_string(kMaxImagePixels) +
                     " pixels in all (4096x4096) are read: make it smaller");
  if (spec.depth > 1)
    throw ImageError(name + ": the image is a volume (" + size + "x" + std::to_string(spec.depth) +
                     "); give a flat image");
  if (spec.nchannels > kMaxImageChannels)
    throw ImageError(name + ": the image has " + std::to_string(spec.nchannels) + " channels; at most " +
                     std::to_string(kMaxImageChannels) + " are read (RGBA are used)");
}

}  // namespace

Image readImage(const std::filesystem::path& file) {
  // Only plain files: a FIFO would block, /dev/zero has no end.
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw ImageError(file.string() + (std::filesystem::exists(file, error)
                                          ? ": cannot read image: not a regular file (a device, FIFO or folder)"
                                          : ": cannot read image: no such file"));
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep PNG's straight alpha as it is
  auto input = OIIO::ImageInput::open(file.string(), &config);
  if (!input)
    throw ImageError(file.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  checkImageSpec(file, spec);
  // Only the channels used (gray, gray + alpha, RGB, RGBA): an image's extra
  // channels are not even decoded into memory.
  const int channels = std::min(spec.nchannels, 4);
  const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<float> raw(count * channels);
  if (spec.format == OIIO::TypeDesc::UINT8) {
    // k / 255.0f exactly, as quantizeToUnorm8 (OIIO multiplies by 1/255).
    std::vector<unsigned char> bytes(raw.size());
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, bytes.data()))
      throw ImageError(file.string() + ": cannot decode image: " + input->geterror());
    for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<float>(bytes[i]) / 255.0f;
  } else if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw ImageError(file.string() + ": cannot decode image: " + input->geterror());
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  if (channels == 4) {
    image.pixels = std::move(raw);  // already RGBA: no second copy
    return image;
  }
  image.pixels.resize(count * 4);
  for (std::size_t p = 0; p < count; ++p) {
    const float* src = &raw[p * channels];
    float* dst = &image.pixels[p * 4];
    if (channels < 3) {  // gray or gray + alpha
      dst[0] = dst[1] = dst[2] = src[0];
      dst[3] = channels == 2 ? src[1] : 1.0f;
    } else {
      for (int c = 0; c < 3; ++c) dst[c] = src[c];
      dst[3] = 1.0f;
    }
  }
  return image;
}

ImageMetadata readImageMetadata(const std::filesystem::path& file) {
  auto input = OIIO::ImageInput::open(file.string());
  if (!input) throw ImageError(file.string() + ": cannot read image: " + OIIO::geterror());
  ImageMetadata metadata;
  for (const auto& attribute : input->spec().extra_attribs)
    if (attribute.type() == OIIO::TypeDesc::STRING)
      metadata[attribute.name().string()] = attribute.get_string();
  return metadata;
}

void writeImage(const std::filesystem::path& file, const Image& image, PixelDepth depth,
                const ImageMetadata& metadata) {
  if (image.empty()) throw ImageError(file.string() + ": refusing to write an empty image");
  const OIIO::TypeDesc type = depth == PixelDepth::UInt8    ? OIIO::TypeDesc::UINT8
                              : depth == PixelDepth::UInt16 ? OIIO::TypeDesc::UINT16
                                                            : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(image.width, image.height, 4, type);
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the pixels hold straight alpha

  // GL's rounding for 8 bits; OIIO's own float->uint8 conversion would also
  // round, but doing it here keeps one definition of it.
  std::vector<unsigned char> bytes;
  const void* data = image.pixels.data();
  OIIO::TypeDesc data_type = OIIO::TypeDesc::FLOAT;
  if (depth == PixelDepth::UInt8) {
    bytes.resize(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = toUnorm8(image.pixels[i]);
    data = bytes.data();
    data_type = OIIO::TypeDesc::UINT8;
  }

  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  // The temporary keeps the extension: OIIO picks the format from it.
  const std::filesystem::path temporary = temporarySibling(file);
  auto output = OIIO::ImageOutput::create(file.string());
  if (!output) throw ImageError(file.string() + ": no image writer for this extension: " + OIIO::geterror());
  if (!output->open(temporary.string(), spec) || !output->write_image(data_type, data) || !output->close()) {
    const std::string why = output->geterror();
    std::filesystem::remove(temporary);
    throw ImageError(file.string() + ": cannot write image: " + why);
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace shadelab

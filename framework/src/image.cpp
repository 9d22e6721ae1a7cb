// Framework internals: students need not read this.
#include "shadelab/image.h"

#include "shadelab/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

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

Image readImage(const std::filesystem::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep PNG's straight alpha as it is
  auto input = OIIO::ImageInput::open(file.string(), &config);
  if (!input)
    throw ImageError(file.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw ImageError(file.string() + ": image has no pixels");
  const int channels = spec.nchannels;
  std::vector<float> raw(static_cast<std::size_t>(spec.width) * spec.height * channels);
  if (spec.format == OIIO::TypeDesc::UINT8) {
    // k / 255.0f exactly, as quantizeToUnorm8 (OIIO multiplies by 1/255).
    std::vector<unsigned char> bytes(raw.size());
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, bytes.data()))
      throw ImageError(file.string() + ": cannot decode image: " + input->geterror());
    for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<float>(bytes[i]) / 255.0f;
  } else if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw ImageError(file.string() + ": cannot decode image: " + input->geterror());
  Image image(spec.width, spec.height, {0, 0, 0, 1});
  for (std::size_t p = 0; p < static_cast<std::size_t>(spec.width) * spec.height; ++p) {
    const float* src = &raw[p * channels];
    float* dst = &image.pixels[p * 4];
    if (channels < 3) {  // gray or gray + alpha
      dst[0] = dst[1] = dst[2] = src[0];
      if (channels == 2) dst[3] = src[1];
    } else {
      for (int c = 0; c < std::min(channels, 4); ++c) dst[c] = src[c];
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

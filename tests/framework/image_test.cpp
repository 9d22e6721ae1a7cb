// Tests of shadelab::Image and its file I/O through OpenImageIO.
#include "shadelab/image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../support/child_run.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;
using Limits = std::numeric_limits<float>;

std::string str(float x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g (%a)", static_cast<double>(x), static_cast<double>(x));
  return buffer;
}

// A fresh directory per test, removed afterwards.
class ImageFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("shadelab-image-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return "[" + s + "]";
  }

  fs::path dir_;
};

// 16 x 16 pixels whose channels together take every byte value k / 255.
Image byteGridImage() {
  Image image(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int k = y * 16 + x;
      image.set(x, y, {k / 255.0f, (255 - k) / 255.0f, ((k * 7) % 256) / 255.0f, 1.0f});
    }
  return image;
}

void expectSameSize(const Image& got, const Image& expected, const fs::path& file) {
  ASSERT_EQ(got.width, expected.width) << file;
  ASSERT_EQ(got.height, expected.height) << file;
  ASSERT_EQ(got.pixels.size(), expected.pixels.size()) << file;
}

// ---- round trips -------------------------------------------------------------

TEST_F(ImageFileTest, Png8BitRoundTripKeepsEveryByte) {
  const Image image = byteGridImage();
  const fs::path file = dir_ / "grid.png";
  writeImage(file, image, PixelDepth::UInt8);
  const Image back = readImage(file);
  expectSameSize(back, image, file);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const int k = toUnorm8(image.pixels[i]);
    EXPECT_EQ(toUnorm8(back.pixels[i]), k) << "pixel " << i / 4 << " channel " << i % 4 << ": wrote " << k
                                           << "/255, read " << str(back.pixels[i]);
    EXPECT_NEAR(back.pixels[i], k / 255.0, 1e-7) << "pixel " << i / 4 << " channel " << i % 4;
  }
}

// Reading an 8-bit file gives exactly k / 255.0f, the value quantizeToUnorm8
// (and so every rendered image) holds: "as writing and re-reading a PNG would".
TEST_F(ImageFileTest, Png8BitReadsExactlyKOver255) {
  const Image image = byteGridImage();
  const fs::path file = dir_ / "grid.png";
  writeImage(file, image, PixelDepth::UInt8);
  const Image back = readImage(file);
  Image quantized = image;
  quantizeToUnorm8(quantized);
  expectSameSize(back, image, file);
  int failures = 0;
  for (std::size_t i = 0; i < image.pixels.size() && failures < 10; ++i) {
    const int k = toUnorm8(image.pixels[i]);
    const float expected = static_cast<float>(k) / 255.0f;
    EXPECT_EQ(quantized.pixels[i], expected) << "quantizeToUnorm8 of " << k << "/255";
    if (back.pixels[i] != expected) {
      ++failures;
      ADD_FAILURE() << "pixel " << i / 4 << " channel " << i % 4 << ": byte " << k << " read as "
                    << str(back.pixels[i]) << ", expected " << k << " / 255.0f = " << str(expected)
                    << " (what quantizeToUnorm8 gives; OpenImageIO's own uint8->float conversion"
                       " multiplies by 1/255 and can be 1 ulp off)";
    }
  }
}

TEST_F(ImageFileTest, Png8BitRoundsLikeGl) {
  Image image(5, 1);
  const float values[] = {0.5f, -1.0f, 2.0f, Limits::quiet_NaN(), 0.2f / 255.0f};
  const float expected[] = {128 / 255.0f, 0.0f, 1.0f, 0.0f, 0.0f};
  for (int x = 0; x < 5; ++x) image.set(x, 0, {values[x], values[x], values[x], 1.0f});
  const fs::path file = dir_ / "rounding.png";
  writeImage(file, image, PixelDepth::UInt8);
  const Image back = readImage(file);
  ASSERT_EQ(back.width, 5);
  for (int x = 0; x < 5; ++x)
    EXPECT_EQ(back.color(x, 0).r, expected[x])
        << "wrote " << str(values[x]) << " to an 8-bit PNG, read " << str(back.color(x, 0).r) << ", expected "
        << str(expected[x]);
}

// Alpha is straight (not premultiplied), as GL's framebuffer holds it: the
// color channels come back unchanged whatever the alpha, also at alpha 0.
void expectAlphaKept(const fs::path& file, PixelDepth depth, double tolerance) {
  Image image(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int k = y * 16 + x;
      image.set(x, y, {200 / 255.0f, 51 / 255.0f, ((k * 7) % 256) / 255.0f, k / 255.0f});
    }
  writeImage(file, image, depth);
  const Image back = readImage(file);
  expectSameSize(back, image, file);
  int failures = 0;
  for (std::size_t i = 0; i < image.pixels.size() && failures < 12; ++i) {
    if (std::fabs(back.pixels[i] - image.pixels[i]) > tolerance) {
      ++failures;
      ADD_FAILURE() << file.filename() << " pixel " << i / 4 << " (alpha " << str(image.pixels[i / 4 * 4 + 3])
                    << ") channel " << "rgba"[i % 4] << ": wrote " << str(image.pixels[i]) << ", read "
                    << str(back.pixels[i])
                    << (i % 4 != 3 ? " (color premultiplied or divided by alpha? PNG alpha is straight)" : "");
    }
  }
}

TEST_F(ImageFileTest, Png8BitKeepsColorIndependentOfAlpha) {
  expectAlphaKept(dir_ / "alpha8.png", PixelDepth::UInt8, 1e-7);
}

TEST_F(ImageFileTest, Png16BitKeepsColorIndependentOfAlpha) {
  expectAlphaKept(dir_ / "alpha16.png", PixelDepth::UInt16, 1.0 / 65535.0);
}

TEST_F(ImageFileTest, ExrKeepsColorIndependentOfAlpha) {
  expectAlphaKept(dir_ / "alpha.exr", PixelDepth::Float, 0.0);
}

TEST_F(ImageFileTest, Png16BitRoundTripWithinOneStep) {
  Image image(32, 8);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : image.pixels) v = unit(rng);
  for (int p = 0; p < 32 * 8; ++p) image.pixels[p * 4 + 3] = 1.0f;  // opaque: alpha has its own test
  for (int x = 0; x < 8; ++x) image.set(x, 0, {0.0f, 1.0f, x / 65535.0f, 1.0f});  // exact ends and steps
  const fs::path file = dir_ / "deep.png";
  writeImage(file, image, PixelDepth::UInt16);
  {
    auto input = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(input) << OIIO::geterror();
    EXPECT_EQ(input->spec().format, OIIO::TypeDesc::UINT16) << file << " is not a 16-bit PNG";
  }
  const Image back = readImage(file);
  expectSameSize(back, image, file);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_NEAR(back.pixels[i], image.pixels[i], 1.0 / 65535.0)
        << "pixel " << i / 4 << " channel " << i % 4 << ": wrote " << str(image.pixels[i]) << ", read "
        << str(back.pixels[i]) << ", expected within 1/65535";
  EXPECT_EQ(back.color(0, 0).r, 0.0f);
  EXPECT_EQ(back.color(0, 0).g, 1.0f);
}

TEST_F(ImageFileTest, ExrFloatRoundTripIsExact) {
  const float special[] = {0.0f,  -0.0f, 1.0f,         -1.0f,           0.5f,           2.0f,
                           1e30f, -1e30f, 1e-30f,      Limits::min(),   Limits::denorm_min(), Limits::max(),
                           -7.25f, 65504.0f, Limits::infinity(), -Limits::infinity()};
  Image image(8, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = special[i % std::size(special)];
  image.pixels[5] = Limits::quiet_NaN();
  const fs::path file = dir_ / "float.exr";
  writeImage(file, image, PixelDepth::Float);
  const Image back = readImage(file);
  expectSameSize(back, image, file);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (std::isnan(image.pixels[i])) {
      EXPECT_TRUE(std::isnan(back.pixels[i])) << "NaN in pixel " << i / 4 << " read back as " << str(back.pixels[i]);
    } else {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(back.pixels[i]), std::bit_cast<std::uint32_t>(image.pixels[i]))
          << "pixel " << i / 4 << " channel " << i % 4 << ": wrote " << str(image.pixels[i]) << ", read "
          << str(back.pixels[i]);
    }
  }
}

// ---- other channel layouts, written with OpenImageIO directly ----------------

void writeRaw(const fs::path& file, int width, int height, int channels, const std::vector<unsigned char>& data) {
  auto output = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(output) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(output->open(file.string(), spec)) << output->geterror();
  ASSERT_TRUE(output->write_image(OIIO::TypeDesc::UINT8, data.data())) << output->geterror();
  ASSERT_TRUE(output->close()) << output->geterror();
}

TEST_F(ImageFileTest, GrayPngReadsAsRgbaWithOpaqueAlpha) {
  std::vector<unsigned char> gray(256);
  for (int i = 0; i < 256; ++i) gray[i] = static_cast<unsigned char>(i);
  const fs::path file = dir_ / "gray.png";
  writeRaw(file, 16, 16, 1, gray);
  const Image image = readImage(file);
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 16);
  for (int i = 0; i < 256; ++i) {
    const Color4 c = image.color(i % 16, i / 16);
    EXPECT_TRUE(toUnorm8(c.r) == i && c.g == c.r && c.b == c.r && c.a == 1.0f)
        << "gray " << i << " read as (" << str(c.r) << ", " << str(c.g) << ", " << str(c.b) << ", " << str(c.a)
        << "), expected (" << i << ", " << i << ", " << i << ", 255)/255";
  }
}

TEST_F(ImageFileTest, RgbPngReadsAsRgbaWithOpaqueAlpha) {
  const std::vector<unsigned char> rgb = {255, 0, 0, 0, 128, 255};
  const fs::path file = dir_ / "rgb.png";
  writeRaw(file, 2, 1, 3, rgb);
  const Image image = readImage(file);
  ASSERT_EQ(image.width, 2);
  EXPECT_TRUE(image.color(0, 0) == Color4(1, 0, 0, 1)) << "first pixel of an RGB PNG";
  const Color4 second = image.color(1, 0);
  EXPECT_TRUE(second.r == 0 && toUnorm8(second.g) == 128 && second.b == 1 && second.a == 1)
      << "second pixel of an RGB PNG: (" << str(second.r) << ", " << str(second.g) << ", " << str(second.b)
      << ", " << str(second.a) << "), expected (0, 128, 255, 255)/255";
}

TEST_F(ImageFileTest, RowZeroIsTheTop) {
  Image image(1, 2);
  image.set(0, 0, {1, 0, 0, 1});
  image.set(0, 1, {0, 0, 1, 1});
  const fs::path file = dir_ / "rows.png";
  writeImage(file, image);
  auto input = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(input) << OIIO::geterror();
  unsigned char raw[8] = {};
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, raw)) << input->geterror();
  EXPECT_EQ(raw[0], 255) << "the first row in the file is red (row 0)";
  EXPECT_EQ(raw[6], 255) << "the second row in the file is blue (row 1)";
}

// ---- metadata ------------------------------------------------------------------

TEST_F(ImageFileTest, MetadataRoundTripsInPngAndExr) {
  // The keys the grader's references use, and a standard one.
  const ImageMetadata metadata = {{"shadelab:renderer", "osmesa llvmpipe (LLVM 15.0.6, 256 bits) Mesa 22.3.6"},
                                  {"shadelab:scene", "ex01/01_parallelogram"},
                                  {"ImageDescription", "shadelab reference: ex01 parallelogram"}};
  for (const char* name : {"meta.png", "meta.exr"}) {
    const fs::path file = dir_ / name;
    writeImage(file, byteGridImage(), fs::path(name).extension() == ".exr" ? PixelDepth::Float : PixelDepth::UInt8,
               metadata);
    const ImageMetadata back = readImageMetadata(file);
    for (const auto& [key, value] : metadata) {
      const auto found = back.find(key);
      ASSERT_NE(found, back.end()) << name << ": attribute " << key << " was not read back";
      EXPECT_EQ(found->second, value) << name << ": attribute " << key;
    }
  }
}

// ---- atomic writes -------------------------------------------------------------

TEST_F(ImageFileTest, WriteLeavesNoTemporaryFile) {
  writeImage(dir_ / "a.png", byteGridImage());
  writeImage(dir_ / "b.exr", byteGridImage(), PixelDepth::Float);
  writeImage(dir_ / "c.png", byteGridImage(), PixelDepth::UInt16);
  const std::vector<std::string> expected = {"a.png", "b.exr", "c.png"};
  EXPECT_EQ(listing(), expected) << "directory after three writes: " << joined(listing());
}

TEST_F(ImageFileTest, OverwriteReplacesTheFileAtomically) {
  const fs::path file = dir_ / "out.png";
  writeImage(file, Image(4, 4, {1, 0, 0, 1}));
  // A second name for the first file: an in-place rewrite would change what it
  // shows, a rename into place leaves it alone.
  const fs::path old_link = dir_ / "old.png";
  fs::create_hard_link(file, old_link);
  writeImage(file, Image(4, 4, {0, 0, 1, 1}));
  EXPECT_TRUE(readImage(file).color(3, 3) == Color4(0, 0, 1, 1)) << file << " does not hold the new image";
  EXPECT_TRUE(readImage(old_link).color(3, 3) == Color4(1, 0, 0, 1))
      << "the old file was rewritten in place instead of replaced by a rename";
  const std::vector<std::string> expected = {"old.png", "out.png"};
  EXPECT_EQ(listing(), expected) << "directory after the overwrite: " << joined(listing());
}

TEST_F(ImageFileTest, FailedWriteLeavesNoFile) {
  const fs::path file = dir_ / "image.unknown-extension";
  try {
    writeImage(file, byteGridImage());
    ADD_FAILURE() << "writing " << file << " did not throw";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(listing().empty()) << "directory after a failed write: " << joined(listing());
}

// ---- errors --------------------------------------------------------------------

// `f` must throw ImageError whose message names `file`.
template <typename F>
void expectImageError(const fs::path& file, F f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << what << ": no exception";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos)
        << what << ": the message does not name " << file << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": threw another exception than ImageError: " << e.what();
  }
}

TEST_F(ImageFileTest, MissingFileThrowsImageErrorNamingIt) {
  const fs::path file = dir_ / "no-such-image.png";
  expectImageError(file, [&] { readImage(file); }, "readImage of a missing file");
  expectImageError(file, [&] { readImageMetadata(file); }, "readImageMetadata of a missing file");
}

TEST_F(ImageFileTest, CorruptFileThrowsImageErrorNamingIt) {
  const fs::path file = dir_ / "corrupt.png";
  {
    std::mt19937 rng(42u);
    std::ofstream out(file, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(rng() & 0xff));
  }
  expectImageError(file, [&] { readImage(file); }, "readImage of random bytes named .png");
}

TEST_F(ImageFileTest, TruncatedPngThrowsImageErrorNamingIt) {
  const fs::path whole = dir_ / "whole.png";
  Image noisy(64, 64);
  std::mt19937 rng(3u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : noisy.pixels) v = unit(rng);
  writeImage(whole, noisy);
  const auto size = fs::file_size(whole);
  const fs::path file = dir_ / "truncated.png";
  fs::copy_file(whole, file);
  fs::resize_file(file, size / 2);
  expectImageError(file, [&] { readImage(file); }, "readImage of a PNG cut in half");
}

TEST_F(ImageFileTest, EmptyImageIsRefused) {
  const fs::path file = dir_ / "empty.png";
  expectImageError(file, [&] { writeImage(file, Image{}); }, "writeImage of a default Image");
  expectImageError(file, [&] { writeImage(file, Image(0, 5)); }, "writeImage of a 0 x 5 image");
  EXPECT_FALSE(fs::exists(file)) << "an empty image was written to " << file;
  EXPECT_TRUE(listing().empty()) << "directory after refused writes: " << joined(listing());
}

// ---- bounds on what a file may claim ---------------------------------------------

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
  return bigEndian(std::uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
}

// A valid PNG header (8-bit RGBA) declaring width x height, with one tiny
// IDAT (an empty zlib stream): a few dozen bytes that promise any size.
void writePngHeader(const fs::path& file, std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = bigEndian(width) + bigEndian(height) + std::string("\x08\x06\x00\x00\x00", 5);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) +
                          pngChunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
                          pngChunk("IEND", "");
  std::ofstream(file, std::ios::binary) << png;
}

// readImage(file) in a child: it must throw an ImageError naming the file and
// each of `mentions`, and stay far below the memory the header asks for.
void expectRefusedWithin(const fs::path& file, std::initializer_list<std::string> mentions, long max_mib = 300) {
  const auto run = testing::runInChild([&] {
    try {
      readImage(file);
    } catch (const ImageError& e) {
      throw std::runtime_error(std::string("ImageError: ") + e.what());
    }
  });
  ASSERT_TRUE(run.finished) << file << ": the child crashed";
  ASSERT_TRUE(run.threw) << file << ": readImage accepted it";
  EXPECT_EQ(run.message.rfind("ImageError: " + file.string(), 0), 0u) << run.message;
  for (const auto& m : mentions) EXPECT_NE(run.message.find(m), std::string::npos) << m << " not in: " << run.message;
  EXPECT_LT(run.peak_rss_mib, max_mib) << file << ": the refusal cost " << run.peak_rss_mib << " MiB";
}

TEST_F(ImageFileTest, PngDeclaringHugeSizeIsRefusedBeforeAllocating) {
  // 60000^2 px would be 57 GB as float RGBA (it ended in std::bad_alloc);
  // 16000^2 fits the side bound but took 3.8 GB before its decode error.
  const fs::path huge = dir_ / "huge.png", big = dir_ / "big.png", wide = dir_ / "wide.png";
  writePngHeader(huge, 60000, 60000);
  writePngHeader(big, 16000, 16000);
  writePngHeader(wide, 5000, 4000);  // each side fine, 20 Mpx in all
  expectRefusedWithin(huge, {"60000x60000", "16384"});
  expectRefusedWithin(big, {"16000x16000", std::to_string(kMaxImagePixels)});
  expectRefusedWithin(wide, {"5000x4000", "make it smaller"});
}

TEST_F(ImageFileTest, ImagesAtTheBoundStillRead) {
  // 4096 x 1 and 1 x 4096 (the scene size bound) and a header at exactly
  // kMaxImagePixels: the last gets past the size check to its decode error.
  for (const auto& [w, h] : {std::pair{4096, 1}, std::pair{1, 4096}}) {
    const fs::path file = dir_ / ("line" + std::to_string(w) + ".png");
    writeImage(file, Image(w, h, {0.2f, 0.4f, 0.6f, 1}));
    const Image got = readImage(file);
    EXPECT_EQ(got.width, w);
    EXPECT_EQ(got.height, h);
    EXPECT_EQ(got.color(w - 1, h - 1), Color4(51, 102, 153, 255) / 255.0f);
  }
  const fs::path at_bound = dir_ / "at_bound.png";
  writePngHeader(at_bound, 4096, 4096);
  const auto run = testing::runInChild([&] { readImage(at_bound); });
  ASSERT_TRUE(run.finished && run.threw);
  EXPECT_EQ(run.message.find("make it smaller"), std::string::npos) << run.message;
}

TEST_F(ImageFileTest, TooManyChannelsAreRefused) {
  const fs::path file = dir_ / "channels.tif";
  OIIO::ImageSpec spec(2, 2, kMaxImageChannels + 4, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> zeros(std::size_t(2 * 2 * spec.nchannels));
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out && out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, zeros.data()) &&
              out->close());
  expectRefusedWithin(file, {std::to_string(kMaxImageChannels + 4) + " channels", "at most 16"});
}

TEST_F(ImageFileTest, DevicesAndFifosAreRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectRefusedWithin(fifo, {"not a regular file"});
  expectImageError("/dev/zero", [] { readImage("/dev/zero"); }, "readImage of /dev/zero");
}

// ---- Image and toUnorm8 ----------------------------------------------------------

TEST(Image, ConstructionFillsEveryPixel) {
  const Image image(3, 2, {0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_EQ(image.pixels.size(), 3u * 2u * 4u);
  EXPECT_FALSE(image.empty());
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      EXPECT_TRUE(image.color(x, y) == Color4(0.1f, 0.2f, 0.3f, 0.4f)) << "pixel (" << x << ", " << y << ")";
  EXPECT_TRUE(Image().empty());
  EXPECT_TRUE(Image(0, 4).empty());
  EXPECT_TRUE(Image(4, 0).empty());
}

TEST(Image, SetAndAtAddressRowMajor) {
  Image image(3, 2);
  image.set(2, 1, {1, 2, 3, 4});
  EXPECT_EQ(image.at(2, 1), image.pixels.data() + (1 * 3 + 2) * 4);
  EXPECT_EQ(image.pixels[(1 * 3 + 2) * 4 + 2], 3.0f);
}

TEST(ToUnorm8, NaNIsZero) {
  EXPECT_EQ(toUnorm8(Limits::quiet_NaN()), 0) << "quiet NaN";
  EXPECT_EQ(toUnorm8(-Limits::quiet_NaN()), 0) << "negative quiet NaN";
  EXPECT_EQ(toUnorm8(Limits::signaling_NaN()), 0) << "signalling NaN";
}

TEST(ToUnorm8, Clamps) {
  for (float c : {-0.0f, -Limits::denorm_min(), -1e-7f, -0.5f, -1e30f, -Limits::infinity()})
    EXPECT_EQ(toUnorm8(c), 0) << "toUnorm8(" << str(c) << "), expected 0";
  for (float c : {1.0f, std::nextafter(1.0f, 2.0f), 1.5f, 1e30f, Limits::max(), Limits::infinity()})
    EXPECT_EQ(toUnorm8(c), 255) << "toUnorm8(" << str(c) << "), expected 255";
}

TEST(ToUnorm8, RoundsToNearest) {
  EXPECT_EQ(toUnorm8(0.5f), 128) << "127.5 rounds half away from zero";
  EXPECT_EQ(toUnorm8(0.25f), 64) << "63.75";
  EXPECT_EQ(toUnorm8(0.75f), 191) << "191.25";
  EXPECT_EQ(toUnorm8(1e-7f), 0) << "255e-7";
  EXPECT_EQ(toUnorm8(std::nextafter(1.0f, 0.0f)), 255) << "254.99998";
  for (int k = 0; k <= 255; ++k) {
    EXPECT_EQ(toUnorm8(k / 255.0f), k) << "toUnorm8(" << k << "/255)";
    if (k < 255) {
      // Two ulps around (k + 0.5) / 255 the exact product decides (see
      // tests/exercises/ex01_color/float_to_unorm8_test.cpp for the one-ulp band where float
      // rounding may go either way).
      const float boundary = static_cast<float>((k + 0.5) / 255.0);
      const float below = std::nextafter(std::nextafter(boundary, 0.0f), 0.0f);
      const float above = std::nextafter(std::nextafter(boundary, 2.0f), 2.0f);
      if (k != 127) {
        EXPECT_EQ(toUnorm8(below), k) << "toUnorm8(" << str(below) << "), just below (" << k << " + 0.5) / 255";
        EXPECT_EQ(toUnorm8(above), k + 1) << "toUnorm8(" << str(above) << "), just above (" << k << " + 0.5) / 255";
      }
    }
  }
}

TEST(QuantizeToUnorm8, SnapsEveryChannelToTheByteGrid) {
  Image image(2, 1);
  image.set(0, 0, {0.1f, -3.0f, 7.0f, Limits::quiet_NaN()});
  image.set(1, 0, {0.5f, 0.001f, 0.999f, 1.0f});
  quantizeToUnorm8(image);
  const Color4 a = image.color(0, 0), b = image.color(1, 0);
  EXPECT_EQ(a.r, 26 / 255.0f) << "0.1 -> 25.5 -> 26";
  EXPECT_EQ(a.g, 0.0f) << "-3 clamps to 0";
  EXPECT_EQ(a.b, 1.0f) << "7 clamps to 1";
  EXPECT_EQ(a.a, 0.0f) << "NaN -> 0";
  EXPECT_EQ(b.r, 128 / 255.0f) << "0.5 -> 128";
  EXPECT_EQ(b.g, 0.0f) << "0.001 -> 0.255 -> 0";
  EXPECT_EQ(b.b, 1.0f) << "0.999 -> 254.745 -> 255";
  EXPECT_EQ(b.a, 1.0f);
}

}  // namespace
}  // namespace shadelab

// Framework internals: students need not read this.
#include "shadelab/texture_images.h"

#include "shadelab/image.h"

#include <cmath>

namespace shadelab::textures {

namespace {
Texture8 blank(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
}
void put(Texture8& t, int i, int j, Color4 c) {
  std::uint8_t* p = &t.rgba[(static_cast<std::size_t>(j) * t.width + i) * 4];
  for (int k = 0; k < 4; ++k) p[k] = shadelab::toUnorm8(c[k]);
}
}  // namespace

Texture8 checkerboard(int width, int height, int squares, Color4 a, Color4 b) {
  Texture8 t = blank(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int ci = i * squares / width, cj = j * squares / height;
      put(t, i, j, (ci + cj) % 2 == 0 ? a : b);
    }
  return t;
}

Texture8 uvGrid(int width, int height, int cells) {
  Texture8 t = blank(width, height);
  const int step_x = std::max(1, width / cells), step_y = std::max(1, height / cells);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const float s = (i + 0.5f) / width, tt = (j + 0.5f) / height;
      const bool line = i % step_x == 0 || j % step_y == 0;
      Color4 c = line ? Color4(0.1f, 0.1f, 0.1f, 1) : Color4(s, tt, 0.5f, 1);
      if (i == 0 && j == 0) c = Color4(1);
      put(t, i, j, c);
    }
  return t;
}

Texture8 gradient(int width, int height, Color4 from, Color4 to) {
  Texture8 t = blank(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const float s = width == 1 ? 0.0f : float(i) / float(width - 1);
      put(t, i, j, from + s * (to - from));
    }
  return t;
}

Texture8 load(const std::filesystem::path& file, RowOrder order) {
  const Image image = readImage(file);
  Texture8 t = blank(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      put(t, x, order == RowOrder::Texture2D ? image.height - 1 - y : y, image.color(x, y));
  return t;
}

Texture toFloat(const Texture8& image) {
  Texture t{image.width, image.height, std::vector<Color4>(static_cast<std::size_t>(image.width) * image.height)};
  for (std::size_t p = 0; p < t.texels.size(); ++p)
    for (int k = 0; k < 4; ++k) t.texels[p][k] = image.rgba[p * 4 + k] / 255.0f;
  return t;
}

Texture8 toUnorm8(const Texture& texture) {
  Texture8 t = blank(texture.width, texture.height);
  for (std::size_t p = 0; p < texture.texels.size(); ++p)
    for (int k = 0; k < 4; ++k) t.rgba[p * 4 + k] = shadelab::toUnorm8(texture.texels[p][k]);
  return t;
}

}  // namespace shadelab::textures

// Framework internals: students need not read this.
// The scene schema's textures: GL's sampler state, texture images (a file or a
// generator) and the cube-map background.
#include <system_error>

#include "scene_reader.h"
#include "shadelab/scene_names.h"

namespace shadelab::detail {

namespace fs = std::filesystem;

// The texture and GL's sampler state; every key optional except "image".
TextureSpec SceneReader::parseTexture(const JsonNode& node) const {
  expectObject(node, "{\"image\": {\"generator\": \"checkerboard\"}, \"mag\": \"nearest\"}");
  checkKeys(node, {"image", "rescale_to_power_of_two", "mipmaps", "mag", "min", "wrap", "border", "env", "upload"});
  TextureSpec t;
  const auto image = member(node, "image");
  if (!image) fail(node, name(node) + " needs an \"image\": {\"file\": ...} or {\"generator\": ...}");
  t.image = parseTextureImage(*image, t.source, t.description);
  if (auto n = member(node, "rescale_to_power_of_two")) t.rescale_to_power_of_two = boolean(*n);
  if (auto n = member(node, "mipmaps")) t.mipmaps = boolean(*n);
  if (auto n = member(node, "mag")) t.sampler.mag = choice(*n, scene_names::kMagFilters);
  if (auto n = member(node, "min")) {
    const auto [filter, mip] = choice(*n, scene_names::kMinFilters);
    t.sampler.min = filter;
    t.sampler.mip = mip;
  }
  if (auto n = member(node, "wrap")) {
    if ((*n)->is_array()) {
      if ((*n)->size() != 2) fail(*n, "wrap must be one mode or [mode_s, mode_t]");
      t.sampler.wrap_s = choice(element(*n, 0), scene_names::kWrapModes);
      t.sampler.wrap_t = choice(element(*n, 1), scene_names::kWrapModes);
    } else {
      t.sampler.wrap_s = t.sampler.wrap_t = choice(*n, scene_names::kWrapModes);
    }
  }
  if (auto n = member(node, "border")) t.sampler.border = color(*n);
  if (auto n = member(node, "env")) t.env = choice(*n, scene_names::kEnvModes);
  if (auto n = member(node, "upload")) t.upload = parsePixelUpload(*n, node);
  return t;
}

// "upload": {"format": "rgb" | "rgba" = "rgb", "alignment": 1 | 2 | 4 | 8 = 4}
// (docs/scenes.md). One level as given: the student unpacks or uploads the
// rows, so nothing else may build levels from them.
PixelUpload SceneReader::parsePixelUpload(const JsonNode& node, const JsonNode& texture) const {
  expectObject(node, "{\"format\": \"rgb\", \"alignment\": 1}");
  checkKeys(node, {"format", "alignment"});
  PixelUpload upload;
  if (auto n = member(node, "format")) upload.components = choice(*n, scene_names::kPixelFormats);
  if (auto n = member(node, "alignment")) {
    upload.alignment = static_cast<int>(integer(*n, 1, 8));
    if (upload.alignment != 1 && upload.alignment != 2 && upload.alignment != 4 && upload.alignment != 8)
      fail(*n, n->path + " must be 1, 2, 4 or 8" + kGlInvalid + "; got " + std::to_string(upload.alignment));
  }
  for (const char* key : {"mipmaps", "rescale_to_power_of_two"})
    if (auto n = member(texture, key); n && boolean(*n))
      failAtKey(*n, n->path + " cannot be used with \"upload\", which hands over one level as it is; remove it");
  return upload;
}

// {"file": "path"} (relative to the scene's folder, or absolute) or
// {"generator": "checkerboard" | "uv_grid" | "gradient", "size": [w, h], ...}.
Texture8 SceneReader::parseTextureImage(const JsonNode& node, TextureImageSpec& spec, std::string& description,
                                        textures::RowOrder order) const {
  expectObject(node, "{\"generator\": \"checkerboard\", \"size\": [64, 64], \"squares\": 8}");
  checkKeys(node, {"file", "generator", "size", "squares", "cells", "colors"});
  if (auto f = member(node, "file")) {
    spec.source = TextureImageSpec::Source::File;
    spec.file = string(*f);
    const fs::path path = fs::path(spec.file).is_absolute() ? fs::path(spec.file) : file().parent_path() / spec.file;
    std::error_code error;
    if (spec.file.empty() || !fs::exists(path, error))
      fail(*f, "cannot find the texture image " + inQuotes(spec.file) + " (looked for " + inQuotes(path.string()) +
                   "); a relative path starts at the scene file's folder");
    description = path.filename().string();
    Texture8 image;
    try {
      image = textures::load(path, order);
    } catch (const std::exception& e) {
      fail(*f, std::string("cannot read the texture image: ") + e.what());
    }
    spend(*f, texels_, std::size_t(image.width) * std::size_t(image.height), kMaxSceneTexels, "texels",
          "use smaller images");
    return image;
  }
  const auto g = member(node, "generator");
  if (!g) fail(node, "a texture image needs \"file\" or \"generator\"");
  spec.source = choice(*g, scene_names::kImageGenerators);
  if (auto n = member(node, "size")) {
    if (!(*n)->is_array() || (*n)->size() != 2) fail(*n, "size must be [width, height] in texels");
    spec.width = integer(element(*n, 0), 1, kMaxImageSize);
    spec.height = integer(element(*n, 1), 1, kMaxImageSize);
  }
  if (auto n = member(node, "colors")) {
    if (!(*n)->is_array() || (*n)->size() != 2) fail(*n, "colors must be two colors [[r, g, b], [r, g, b]]");
    spec.first = color(element(*n, 0));
    spec.second = color(element(*n, 1));
  }
  const int w = spec.width, h = spec.height;
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  spend(member(node, "size") ? *member(node, "size") : node, texels_, std::size_t(w) * std::size_t(h),
        kMaxSceneTexels, "texels", "make the textures smaller");
  switch (spec.source) {
    case TextureImageSpec::Source::Checkerboard:
      if (auto n = member(node, "squares")) spec.squares = integer(*n, 1, 4096);
      description = "checkerboard " + size;
      return textures::checkerboard(w, h, spec.squares, spec.first, spec.second);
    case TextureImageSpec::Source::UvGrid:
      if (auto n = member(node, "cells")) spec.cells = integer(*n, 1, 4096);
      description = "uv grid " + size;
      return textures::uvGrid(w, h, spec.cells);
    case TextureImageSpec::Source::Gradient:
      description = "gradient " + size;
      return textures::gradient(w, h, spec.first, spec.second);
    case TextureImageSpec::Source::File: break;  // handled above
  }
  return {};
}

void SceneReader::parseCubeMap(const JsonNode& node, Scene& scene) const {
  if (!node->is_array() || node->size() != 6)
    fail(node, "background_cube_map must list 6 square images in GL's face order +X, -X, +Y, -Y, +Z, -Z");
  if (scene.camera.projection != Camera::Projection::Perspective)
    fail(node, "a cube-map background needs a perspective camera: it is looked up by the viewing direction");
  std::array<Texture8, 6> faces;
  for (std::size_t f = 0; f < 6; ++f) {
    std::string unused;
    faces[f] = parseTextureImage(element(node, f), scene.background_cube_map_images[f], unused,
                                 textures::RowOrder::CubeFace);
    if (faces[f].width != faces[f].height || faces[f].width != faces[0].width)
      fail(element(node, f), "cube-map faces must be square and all the same size; this one is " +
                                 std::to_string(faces[f].width) + "x" + std::to_string(faces[f].height));
  }
  scene.background_cube_map = std::move(faces);
}

}  // namespace shadelab::detail

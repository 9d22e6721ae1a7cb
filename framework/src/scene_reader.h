// Framework internals: students need not read this.
// The scene schema: reads one scene document into a Scene and checks every value
// against what GL 2.1 accepts (docs/scenes.md lists the keys and ranges). Each
// part of the scene has its own source file:
//   scene_reader.cpp    the top level, the camera, loadScene
//   scene_objects.cpp   objects: meshes, transforms, vertex colors, texcoords
//   scene_lights.cpp    materials, lights, the light model
//   scene_textures.cpp  textures, texture images, the cube-map background
//   scene_primitives.cpp  points, lines and polygon modes
// "grading" is kept as written, for the grader (shadelab/grader/tolerance.h).
// The enum names are in shadelab/scene_names.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "shadelab/json_reader.h"
#include "shadelab/scene.h"
#include "shadelab/texture_images.h"

namespace shadelab::detail {

inline constexpr int kMaxImageSize = 4096;    // image width and height
inline constexpr int kMaxMeshCount = 4096;    // mesh generator counts, as meshes.cpp allows
inline constexpr std::size_t kMaxLights = 8;  // GL_MAX_LIGHTS in GL 2.1
// What one scene may make, over all its objects: a 70-byte scene asking for a
// 4096 x 4096 sphere took 1.3 GB and 16 s, twenty 4096^2 textures 1.4 GB. The
// largest scenes have about 5000 vertices and 6 x 1024^2 texels.
inline constexpr std::size_t kMaxSceneVertices = 1u << 20;  // ~75 MB of mesh, e.g. a 1023 x 1023 sphere
inline constexpr std::size_t kMaxSceneTexels = 1u << 24;    // 64 MiB as 8-bit RGBA, e.g. one 4096^2 texture

inline const std::string kGlInvalid = " (GL rejects other values with GL_INVALID_VALUE)";

std::string shortNumber(float value);  // shortest form, e.g. "0.2"
std::string vectorText(Vec3 v);        // "(x, y, z)"

class SceneReader : public JsonReader {
 public:
  explicit SceneReader(std::shared_ptr<const JsonDocument> document)
      : JsonReader(std::move(document), "the scene") {}

  Scene load() const;

  Vec3 vec3(const JsonNode& node) const;
  Color4 color(const JsonNode& node) const;

  Camera parseCamera(const JsonNode& node, float aspect) const;
  Object parseObject(const JsonNode& node) const;
  Transform parseTransform(const JsonNode& node) const;
  Material parseMaterial(const JsonNode& node) const;
  Light parseLight(const JsonNode& node, std::size_t index) const;
  LightModel parseLightModel(const JsonNode& node) const;
  ex04::Fog parseFog(const JsonNode& node) const;
  TextureSpec parseTexture(const JsonNode& node) const;
  void parseCubeMap(const JsonNode& node, Scene& scene) const;

  // Adds `amount` to a scene-wide count (vertices_, texels_); fails at `node`
  // when that goes over `budget`. Generators are charged before they run.
  void spend(const JsonNode& node, std::size_t& used, std::size_t amount, std::size_t budget, const char* what,
             const std::string& fix) const;

 private:
  // Returns the kind's name.
  std::string parseMesh(const JsonNode& node, Object& object) const;
  void parseVertexColors(const JsonNode& node, Object& object) const;
  void parseTexcoords(const JsonNode& node, Object& object) const;
  void checkObjectTexGen(const JsonNode& node, const Object& object) const;
  Texture8 parseTextureImage(const JsonNode& node, TextureImageSpec& spec, std::string& description,
                             textures::RowOrder order = textures::RowOrder::Texture2D) const;
  PixelUpload parsePixelUpload(const JsonNode& node, const JsonNode& texture) const;
  void checkPipelineNeeds(const JsonNode& root, const Scene& scene) const;
  void checkColorMaterial(const JsonNode& root, const Scene& scene) const;
  void checkTexGen(const JsonNode& root, const Scene& scene) const;
  void checkLooks(const JsonNode& root, const Scene& scene) const;
  // Points and lines (scene_primitives.cpp).
  Mesh parseVertices(const JsonNode& node, MeshSpec& spec) const;
  void parsePointsAndLines(const JsonNode& node, Object& object) const;
  float pixelSize(const JsonNode& node) const;
  std::uint16_t stipplePattern(const JsonNode& node) const;
  void checkPointsAndLines(const JsonNode& root, const Scene& scene) const;

  mutable std::size_t vertices_ = 0, texels_ = 0;
};

}  // namespace shadelab::detail

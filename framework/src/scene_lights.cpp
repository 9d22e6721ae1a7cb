// Framework internals: students need not read this.
// The scene schema's lighting: materials, lights (GL_LIGHT0..7) and the light model,
// with GL 2.1's ranges.
#include "scene_reader.h"
#include "shadelab/scene_names.h"

namespace shadelab {

Light defaultLight(std::size_t index) {
  Light light;
  if (index == 0) light.diffuse = light.specular = Color4(1, 1, 1, 1);  // GL_LIGHT0's defaults
  return light;
}

namespace detail {

Material SceneReader::parseMaterial(const JsonNode& node) const {
  expectObject(node, "{\"diffuse\": [1, 0, 0], \"shininess\": 32}");
  checkKeys(node, {"ambient", "diffuse", "specular", "emission", "shininess"});
  Material material;
  if (auto n = member(node, "ambient")) material.ambient = color(*n);
  if (auto n = member(node, "diffuse")) material.diffuse = color(*n);
  if (auto n = member(node, "specular")) material.specular = color(*n);
  if (auto n = member(node, "emission")) material.emission = color(*n);
  if (auto n = member(node, "shininess")) material.shininess = floatIn(*n, 0, 128, "[0, 128]" + kGlInvalid);
  return material;
}

Light SceneReader::parseLight(const JsonNode& node, std::size_t index) const {
  expectObject(node, "{\"position\": [0, 0, 1, 0], \"diffuse\": [1, 1, 1]}");
  checkKeys(node, {"kind", "position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                   "spot_cutoff", "attenuation"});
  Light light = defaultLight(index);
  if (auto n = member(node, "position")) {
    const auto v = floats(*n, {4},
                          "an array of 4 numbers [x, y, z, w] (w = 0: a directional light "
                          "toward (x, y, z); w = 1: a light at (x, y, z))");
    light.position = {v[0], v[1], v[2], v[3]};
  }
  if (auto n = member(node, "ambient")) light.ambient = color(*n);
  if (auto n = member(node, "diffuse")) light.diffuse = color(*n);
  if (auto n = member(node, "specular")) light.specular = color(*n);
  if (auto n = member(node, "spot_direction")) light.spot_direction = vec3(*n);
  if (auto n = member(node, "spot_exponent"))
    light.spot_exponent = floatIn(*n, 0, 128, "[0, 128]" + kGlInvalid);
  if (auto n = member(node, "spot_cutoff")) {
    const float cutoff = floating(*n);
    if (!((cutoff >= 0 && cutoff <= 90) || cutoff == 180)) {
      fail(*n, n->path + " must be in [0, 90], or 180 for no spotlight" + kGlInvalid + "; got " + shown(**n));
    }
    light.spot_cutoff = cutoff;
  }
  if (auto n = member(node, "attenuation")) {
    if (!n->value->is_array() || n->value->size() != 3) {
      fail(*n, n->path + " must be [constant, linear, quadratic], e.g. [1, 0, 0]; got " + shown(**n));
    }
    float k[3];
    for (std::size_t i = 0; i < 3; ++i) {
      const JsonNode term = element(*n, i);
      k[i] = floating(term);
      if (!(k[i] >= 0)) {
        fail(term, term.path +
                       " must be >= 0 (GL rejects negative attenuation with "
                       "GL_INVALID_VALUE); got " +
                       shown(*term));
      }
    }
    light.constant_attenuation = k[0];
    light.linear_attenuation = k[1];
    light.quadratic_attenuation = k[2];
  }
  // GL has no light kinds, only a position's w and a cutoff; an optional "kind"
  // states the intent, and is checked against them.
  if (auto n = member(node, "kind")) {
    const LightKind kind = choice(*n, scene_names::kLightKinds);
    const bool at_infinity = light.position.w == 0;
    const bool spot = light.spot_cutoff != 180;
    if (kind == LightKind::Directional && (!at_infinity || spot))
      fail(*n, "a directional light needs \"position\" with w = 0 and no \"spot_cutoff\"; got w = " +
                   std::to_string(light.position.w));
    if (kind == LightKind::Point && (at_infinity || spot))
      fail(*n, "a point light needs \"position\" with w != 0 (e.g. [1, 2, 3, 1]) and no \"spot_cutoff\"");
    if (kind == LightKind::Spot && (at_infinity || !spot))
      fail(*n, "a spot light needs \"position\" with w != 0 and a \"spot_cutoff\" in [0, 90]");
  }
  return light;
}

LightModel SceneReader::parseLightModel(const JsonNode& node) const {
  expectObject(node, "{\"ambient\": [0.2, 0.2, 0.2], \"local_viewer\": true}");
  checkKeys(node, {"ambient", "local_viewer", "two_side"});
  LightModel model;
  if (auto n = member(node, "ambient")) model.ambient = color(*n);
  if (auto n = member(node, "local_viewer")) model.local_viewer = boolean(*n);
  if (auto n = member(node, "two_side")) model.two_side = boolean(*n);
  return model;
}

}  // namespace detail
}  // namespace shadelab

// Framework internals: students need not read this.
// The scene schema's top level and its camera; loadScene. The keys, defaults and
// ranges are listed in docs/scenes.md; every field is optional and takes GL 2.1's
// default (scene.h).
#include "scene_reader.h"

#include <charconv>
#include <glm/gtc/matrix_transform.hpp>
#include <system_error>
#include <utility>

#include "shadelab/scene_names.h"

namespace shadelab {

Mat4 Camera::projectionMatrix() const {
  if (projection == Projection::Perspective) {
    return glm::perspective(glm::radians(fovy), aspect, near, far);
  }
  return glm::ortho(left, right, bottom, top, near, far);
}

Mat4 Camera::viewMatrix() const {
  if (eye == Vec3(0, 0, 0) && target == Vec3(0, 0, -1) && up == Vec3(0, 1, 0)) return Mat4(1);
  return glm::lookAt(eye, target, up);
}

Mat4 Transform::matrix() const {
  Mat4 m = glm::translate(Mat4(1), translate);
  // Like Mesa's glRotate, a (nearly) zero axis rotates nothing instead of giving NaN.
  if (rotate_degrees != 0 && glm::length(rotate_axis) > 1e-4f) {
    m = glm::rotate(m, glm::radians(rotate_degrees), rotate_axis);
  }
  return glm::scale(m, scale);
}

namespace detail {

namespace fs = std::filesystem;

std::string shortNumber(float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string vectorText(Vec3 v) {
  return "(" + shortNumber(v.x) + ", " + shortNumber(v.y) + ", " + shortNumber(v.z) + ")";
}

namespace {

std::string exerciseOf(const fs::path& file) {
  std::error_code error;
  fs::path absolute = fs::absolute(file, error);
  if (error) absolute = file;
  const fs::path folder = absolute.lexically_normal().parent_path();
  if (folder.filename() == "scenes" && folder.has_parent_path()) {
    return folder.parent_path().filename().string();
  }
  return folder.filename().string();
}

}  // namespace

Vec3 SceneReader::vec3(const JsonNode& node) const {
  const auto v = floats(node, {3}, "an array of 3 numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

Color4 SceneReader::color(const JsonNode& node) const {
  const auto v = floats(node, {3, 4}, "a color [r, g, b] or [r, g, b, a]");
  return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

void SceneReader::spend(const JsonNode& node, std::size_t& used, std::size_t amount, std::size_t budget,
                        const char* what, const std::string& fix) const {
  if (amount <= budget && used + amount <= budget) {
    used += amount;
    return;
  }
  fail(node, name(node) + " would bring the scene to " + std::to_string(used + amount) + " " + what +
                 ", more than the " + std::to_string(budget) + " a scene may have; " + fix);
}

Scene SceneReader::load() const {
  const JsonNode root = this->root();
  if (!root->is_object()) {
    fail(root, "a scene file holds one JSON object, e.g. {\"objects\": [...]}; got " + shown(*root));
  }
  checkNoDuplicateKeys();
  checkKeys(root, {"title", "description", "size", "pipeline", "shade_model", "specular_model", "background",
                   "background_cube_map", "camera", "objects", "lighting", "lights", "light_model", "fog",
                   "grading"});

  Scene scene;
  scene.file = file();
  scene.name = file().stem().string();
  scene.exercise = exerciseOf(file());
  if (auto n = member(root, "title")) scene.title = string(*n);
  if (auto n = member(root, "description")) scene.description = string(*n);
  if (auto n = member(root, "size")) {
    if (!n->value->is_array() || n->value->size() != 2) {
      fail(*n, "size must be [width, height] in pixels, e.g. [256, 256]; got " + shown(**n));
    }
    scene.width = integer(element(*n, 0), 1, kMaxImageSize);
    scene.height = integer(element(*n, 1), 1, kMaxImageSize);
  }
  if (auto n = member(root, "pipeline")) scene.pipeline = choice(*n, scene_names::kPipelines);
  if (auto n = member(root, "shade_model")) scene.shade_model = choice(*n, scene_names::kShadeModels);
  if (auto n = member(root, "specular_model")) scene.specular_model = choice(*n, scene_names::kSpecularModels);
  if (auto n = member(root, "background")) scene.background = color(*n);

  const float aspect = float(scene.width) / float(scene.height);
  scene.camera.aspect = aspect;
  if (auto n = member(root, "camera")) scene.camera = parseCamera(*n, aspect);

  if (auto n = member(root, "objects")) {
    expectArray(*n, "objects, e.g. [{\"mesh\": {\"kind\": \"cube\"}}]");
    for (std::size_t i = 0; i < n->value->size(); ++i) scene.objects.push_back(parseObject(element(*n, i)));
  }
  if (auto n = member(root, "background_cube_map")) parseCubeMap(*n, scene);
  checkPipelineNeeds(root, scene);

  const auto lights = member(root, "lights");
  if (lights) {
    expectArray(*lights, "lights, e.g. [{\"position\": [0, 0, 1, 0]}]");
    if (lights->value->size() > kMaxLights) {
      fail(element(*lights, kMaxLights),
           "lights has " + std::to_string(lights->value->size()) +
               " entries, but GL 2.1 has at most 8 lights (GL_MAX_LIGHTS); remove " +
               std::to_string(lights->value->size() - kMaxLights) + " of them");
    }
    for (std::size_t i = 0; i < lights->value->size(); ++i) {
      scene.lights.push_back(parseLight(element(*lights, i), i));
    }
  }
  scene.lighting = lights.has_value();
  if (auto n = member(root, "lighting")) scene.lighting = boolean(*n);
  if (auto n = member(root, "fog")) scene.fog = parseFog(*n);
  if (scene.pipeline == Pipeline::Gouraud && !scene.lighting && !scene.fog && !usesPointsOrLines(scene)) {
    fail(*member(root, "pipeline"),
         "the gouraud pipeline shades every vertex with your shade() (exercise 02) or fogs it with your fog "
         "functions (exercise 04), so the scene needs \"lights\" or \"fog\"; an unlit scene without fog uses "
         "\"gl\" or \"phong\"");
  }
  if (auto n = member(root, "light_model")) scene.light_model = parseLightModel(*n);
  if (auto n = member(root, "grading")) scene.grading = section(*n);
  checkColorMaterial(root, scene);
  checkTexGen(root, scene);
  checkLooks(root, scene);
  checkPointsAndLines(root, scene);
  return scene;
}

// Colour material changes how a lit object's vertex colors reach its material
// (docs/scenes.md, "Every key"): it needs lighting, and the framework draws
// such objects itself, untextured.
void SceneReader::checkColorMaterial(const JsonNode& root, const Scene& scene) const {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (!o.color_material) continue;
    const JsonNode key = *member(element(*member(root, "objects"), i), "color_material");
    if (!scene.lighting)
      failAtKey(key, key.path + " makes material colors follow glColor, which only matters under lighting; "
                                "give the scene \"lights\" or remove it");
    if (o.texture)
      failAtKey(key, key.path + " cannot be combined with a texture; draw the textured object without it");
  }
}

// What each pipeline can texture (docs/scenes.md, "Pipelines").
void SceneReader::checkPipelineNeeds(const JsonNode& root, const Scene& scene) const {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const JsonNode object = element(*member(root, "objects"), i);
    if (o.texture && scene.pipeline == Pipeline::Gouraud)
      fail(*member(object, "texture"), "textures are sampled by GL (\"gl\") or by your sampler per pixel "
                                       "(\"phong\"); the gouraud pipeline has no texturing");
    if (o.texcoords_from == TexcoordSource::LatLong && scene.pipeline != Pipeline::Phong)
      fail(*member(object, "texcoords"), "\"texcoords\": \"lat_long\" maps every pixel with your latLongMapping, "
                                         "so it needs \"pipeline\": \"phong\"");
  }
}

// Generated texture coordinates (docs/scenes.md, "Every key"): GL or the phong
// pipeline textures them, unlit (GL_NORMALIZE is the framework's to set, and
// the lit pipelines' is the student's), and a reflection map needs a cube map.
void SceneReader::checkTexGen(const JsonNode& root, const Scene& scene) const {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (texGen(o) == TexGenMode::None) continue;
    const JsonNode key = *member(element(*member(root, "objects"), i), "texcoords");
    if (scene.pipeline == Pipeline::Gouraud)
      failAtKey(key, key.path + " is texturing, which the gouraud pipeline has none of; use \"gl\" or \"phong\"");
    if (scene.lighting)
      failAtKey(key, key.path + " is for unlit scenes here: remove the scene's \"lights\" or the key");
    if (texGen(o) == TexGenMode::ReflectionMap && !scene.background_cube_map)
      failAtKey(key, key.path + " mirrors the scene's surroundings: give the scene a \"background_cube_map\"");
  }
}

// GL_FOG's state (docs/scenes.md, "Every key"): glFog rejects a negative
// density, and clamps the fog color to [0, 1], which the C++ pipelines would
// not; so a color outside [0, 1] is refused here rather than drawn two ways.
ex04::Fog SceneReader::parseFog(const JsonNode& node) const {
  expectObject(node, "{\"mode\": \"linear\", \"start\": 2, \"end\": 10, \"color\": [0.5, 0.5, 0.5]}");
  checkKeys(node, {"mode", "density", "start", "end", "color"});
  ex04::Fog fog;
  if (auto n = member(node, "mode")) fog.mode = choice(*n, scene_names::kFogModes);
  if (auto n = member(node, "density")) fog.density = floatIn(*n, 0, 1e6f, "[0, 1e6]" + kGlInvalid);
  if (auto n = member(node, "start")) fog.start = floatIn(*n, -1e6f, 1e6f, "[-1e6, 1e6]");
  if (auto n = member(node, "end")) fog.end = floatIn(*n, -1e6f, 1e6f, "[-1e6, 1e6]");
  if (auto n = member(node, "color")) {
    fog.color = color(*n);
    for (int i = 0; i < 4; ++i)
      if (!(fog.color[i] >= 0 && fog.color[i] <= 1))
        fail(*n, n->path + " must have components in [0, 1] (GL clamps the fog color there); got " +
                     shortNumber(fog.color[i]));
  }
  return fog;
}

Camera SceneReader::parseCamera(const JsonNode& node, float aspect) const {
  expectObject(node, "{\"projection\": \"perspective\", \"eye\": [0, 0, 5]}");
  checkKeys(node,
            {"projection", "left", "right", "bottom", "top", "near", "far", "fovy", "eye", "target", "up"});
  Camera camera;
  camera.aspect = aspect;
  if (auto n = member(node, "projection")) camera.projection = choice(*n, scene_names::kProjections);
  const bool perspective = camera.projection == Camera::Projection::Perspective;
  if (perspective) {
    camera.near = 0.1f;
    camera.far = 100;
    for (const std::string_view key : {"left", "right", "bottom", "top"}) {
      if (auto n = member(node, key)) {
        failAtKey(*n, n->path +
                          " applies only to \"projection\": \"orthographic\"; a perspective "
                          "camera's box follows from fovy, the aspect of size, near and far");
      }
    }
  } else if (auto n = member(node, "fovy")) {
    failAtKey(*n, n->path +
                      " applies only to \"projection\": \"perspective\"; add that or remove "
                      "fovy (an orthographic camera uses left, right, bottom, top)");
  }
  const auto read = [&](std::string_view key, float& target) {
    if (auto n = member(node, key)) target = floating(*n);
  };
  read("left", camera.left);
  read("right", camera.right);
  read("bottom", camera.bottom);
  read("top", camera.top);
  read("near", camera.near);
  read("far", camera.far);
  read("fovy", camera.fovy);
  if (auto n = member(node, "eye")) camera.eye = vec3(*n);
  if (auto n = member(node, "target")) camera.target = vec3(*n);
  if (auto n = member(node, "up")) camera.up = vec3(*n);

  if (perspective) {
    if (!(camera.fovy > 0 && camera.fovy < 180)) {
      fail(firstOf(node, {"fovy"}), "camera.fovy must be in (0, 180) degrees; got " + shortNumber(camera.fovy));
    }
    if (!(camera.near > 0)) {
      fail(firstOf(node, {"near"}),
           "camera.near must be > 0 for a perspective camera "
           "(it is the distance to the near plane); got " +
               shortNumber(camera.near));
    }
    if (!(camera.far > camera.near)) {
      fail(firstOf(node, {"far", "near"}), "camera.far must be greater than camera.near (" +
                                               shortNumber(camera.near) + "); got " + shortNumber(camera.far));
    }
  } else {
    const auto differ = [&](float a, float b, const char* key_a, const char* key_b) {
      if (a != b) return;
      fail(firstOf(node, {key_b, key_a}), std::string("camera.") + key_a + " and camera." + key_b +
                                              " must differ (glOrtho gives GL_INVALID_VALUE "
                                              "otherwise); both are " +
                                              shortNumber(a));
    };
    differ(camera.left, camera.right, "left", "right");
    differ(camera.bottom, camera.top, "bottom", "top");
    differ(camera.near, camera.far, "near", "far");
  }
  const Vec3 forward = camera.target - camera.eye;
  if (glm::length(forward) == 0) {
    fail(firstOf(node, {"target", "eye"}),
         "camera.eye and camera.target must differ (the camera "
         "looks from eye toward target); both are " +
             vectorText(camera.eye));
  }
  const float up_length = glm::length(camera.up);
  if (!(up_length > 0) || glm::length(glm::cross(glm::normalize(forward), camera.up)) <= 1e-6f * up_length) {
    fail(firstOf(node, {"up"}), "camera.up " + vectorText(camera.up) +
                                    " must be nonzero and not parallel to the view direction "
                                    "target - eye " +
                                    vectorText(forward) + ", e.g. [0, 1, 0]");
  }
  return camera;
}

}  // namespace detail

Scene loadScene(const std::filesystem::path& file) {
  auto document = JsonDocument::read(file, "scene file");
  return detail::SceneReader(std::move(document)).load();
}

Scene loadSceneText(const std::filesystem::path& file, std::string text) {
  auto document = JsonDocument::parse(file, std::move(text));
  return detail::SceneReader(std::move(document)).load();
}

}  // namespace shadelab

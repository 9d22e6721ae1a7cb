// Framework internals: students need not read this.
// loadScene: reads one JSON scene file and checks every value against what GL 2.1
// accepts, reporting each mistake with its file, line and column and a way to fix it.
//
// The format (every field optional; the defaults are scene.h's, i.e. GL 2.1's):
//   {
//     "title": "...", "description": "...",
//     "size": [width, height],                 integers in [1, 4096]; default [256, 256]
//     "pipeline": "gl" | "gouraud" | "phong",
//     "shade_model": "smooth" | "flat",
//     "specular_model": "blinn" | "phong",     which specular term shade() uses (gouraud/phong)
//     "background": [r, g, b] or [r, g, b, a],
//     "camera": {
//       "projection": "orthographic" | "perspective",
//       "left", "right", "bottom", "top",      orthographic only (glOrtho box)
//       "fovy",                                perspective only, degrees in (0, 180);
//                                              the aspect is size's width / height
//       "near", "far",                         ortho default -1/1, perspective 0.1/100
//       "eye", "target", "up": [x, y, z]       gluLookAt; the defaults give an identity view
//     },
//     "objects": [{
//       "mesh": {"kind": "parallelogram" | "triangle" | "quad" | "cube"
//                      | "polygon" (+ "sides", required)
//                      | "sphere" (+ "stacks" = 16, "slices" = 32)
//                      | "plane" (+ "nx" = 1, "ny" = 1)
//                      | "torus" (+ "major_radius" = 1, "minor_radius" = 0.25,
//                                   "rings" = 32, "sides" = 16)
//                      | "obj" (+ "file", relative to the scene file's folder and inside it)},
//               required unless "draw" is "parallelogram"
//       "transform": {"translate": [x, y, z], "rotate": [degrees, ax, ay, az],
//                     "scale": [x, y, z] or a number},
//       "material": {"ambient", "diffuse", "specular", "emission": [r, g, b(, a)],
//                    "shininess": [0, 128]},
//       "color": [r, g, b(, a)],                the object's glColor; also fills the
//                                              per-vertex colors when none are given
//       "colors": [[r, g, b(, a)], ...],        one per mesh vertex
//       "colors_ub": [[r, g, b], ...],          one per mesh vertex, integers in [0, 255]
//       "draw": "parallelogram" | "colored_mesh_3f" | "colored_mesh_3ub"   (unlit gl scenes)
//       "normals": "mesh" | "face" | "smooth"   the generator's, or computed by the
//                                              student's faceNormal / smoothNormals
//     }],
//     "lighting": true | false,                default: whether "lights" is given
//     "lights": [{                             at most 8, GL_LIGHT0 first
//       "kind": "directional" | "point" | "spot",  optional, checked against position/cutoff
//       "position": [x, y, z, w], "ambient", "diffuse", "specular": [r, g, b(, a)],
//       "spot_direction": [x, y, z], "spot_exponent": [0, 128],
//       "spot_cutoff": [0, 90] or 180, "attenuation": [k0, k1, k2] (each >= 0)
//     }],
//     "light_model": {"ambient": [r, g, b(, a)], "local_viewer": bool, "two_side": bool},
//     "grading": {"points": > 0, "visibility": "public" | "hidden",
//                 "tolerance": {"channel_threshold": [0, 255], "position_tolerance": [0, 4],
//                               "max_failing_fraction": [0, 1], "max_rmse": (0, 255],
//                               "zero_credit_fraction": [0, 1], "why": "text"}}
//   Defaults for every field of "grading" come from the exercise's grading.json.
//   }
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "bounded_file.h"
#include "json_locator.h"
#include "shadelab/meshes.h"
#include "shadelab/scene.h"
#include "shadelab/texture_images.h"

namespace shadelab {
namespace {

std::string formatSceneError(const std::filesystem::path& file, int line, int column,
                             const std::string& message) {
  std::string out = file.string();
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  out += ": error: ";
  out += message;
  return out;
}

}  // namespace

SceneError::SceneError(std::filesystem::path file, int line, int column, const std::string& message)
    : std::runtime_error(formatSceneError(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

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

namespace {

namespace fs = std::filesystem;
using detail::JsonLocator;
using detail::TextPosition;
using nlohmann::json;

constexpr int kMaxSize = 4096;   // image width and height
constexpr int kMaxCount = 4096;  // mesh generator counts, as meshes.cpp allows
constexpr std::size_t kMaxLights = 8;
// Scene and grading.json files are read whole before parsing; the largest
// scene is about 2 KB, so this only stops the wrong file (or a hostile one).
constexpr std::uintmax_t kMaxJsonFileBytes = 4u << 20;
// What one scene may make, over all its objects: a 70-byte scene asking for a
// 4096 x 4096 sphere took 1.3 GB and 16 s, twenty 4096^2 textures 1.4 GB. The
// largest scenes have about 5000 vertices and 6 x 1024^2 texels.
constexpr std::size_t kMaxSceneVertices = 1u << 20;  // ~75 MB of mesh, e.g. a 1023 x 1023 sphere
constexpr std::size_t kMaxSceneTexels = 1u << 24;    // 64 MiB as 8-bit RGBA, e.g. one 4096^2 texture

// A value of the document with its JSON pointer (for positions) and its path as
// the messages spell it, e.g. "objects[0].material.shininess".
struct Node {
  const json* value;
  std::string pointer;
  std::string path;

  const json& operator*() const { return *value; }
  const json* operator->() const { return value; }
};

std::string inQuotes(std::string_view text) {
  return json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace);
}

// A value as the message shows it after "got": its JSON, shortened.
std::string shown(const json& value) {
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax) {
    std::size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "...";
  }
  return text;
}

std::string number(float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string vector(Vec3 v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }

std::string join(const std::vector<std::string_view>& words) {
  std::string out;
  for (const std::string_view word : words) {
    if (!out.empty()) out += ", ";
    out += inQuotes(word);
  }
  return out;
}

// Optimal string alignment distance: Levenshtein plus adjacent transpositions.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// " (did you mean \"lights\"?)" when a known word is within edit distance 2.
std::string suggestion(std::string_view word, const std::vector<std::string_view>& known) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (const std::string_view candidate : known) {
    const std::size_t distance = editDistance(word, candidate);
    if (distance < best_distance && distance < std::max(word.size(), candidate.size())) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best.empty() ? std::string() : " (did you mean " + inQuotes(best) + "?)";
}

// One JSON pointer segment, unescaped: "a~1b" -> "a/b".
std::string unescapeSegment(std::string segment) {
  for (std::size_t k = 0; (k = segment.find('~', k)) != std::string::npos; ++k) {
    segment.replace(k, 2, segment.compare(k, 2, "~1") == 0 ? "/" : "~");
  }
  return segment;
}

// "/objects/0/mesh" -> "objects[0].mesh"; for messages about a pointer only.
std::string pathOfPointer(const std::string& pointer) {
  std::string path;
  std::size_t start = 1;
  while (start <= pointer.size() && !pointer.empty()) {
    std::size_t end = pointer.find('/', start);
    if (end == std::string::npos) end = pointer.size();
    const std::string segment = unescapeSegment(pointer.substr(start, end - start));
    const bool index = !segment.empty() && std::all_of(segment.begin(), segment.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
    if (index)
      path += "[" + segment + "]";
    else
      path += (path.empty() ? "" : ".") + segment;
    start = end + 1;
  }
  return path;
}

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

class Loader {
 public:
  Loader(fs::path file, const JsonLocator& locator, Grading defaults = {})
      : file_(std::move(file)), locator_(locator), defaults_(std::move(defaults)) {}

  Scene load() const;
  // An exercise's grading.json: {"about": "...", "grading": {"points": 1, "tolerance": {...}}}.
  Grading loadGradingDefaults() const;

 private:
  using Keys = std::vector<std::string_view>;

  [[noreturn]] void fail(const Node& node, const std::string& message) const {
    const TextPosition at = locator_.valuePosition(node.pointer);
    throw SceneError(file_, at.line, at.column, message);
  }
  [[noreturn]] void failAtKey(const Node& node, const std::string& message) const {
    TextPosition at = locator_.keyPosition(node.pointer);
    if (at.line == 0) at = locator_.valuePosition(node.pointer);
    throw SceneError(file_, at.line, at.column, message);
  }

  static std::string name(const Node& node) { return node.path.empty() ? "the scene" : node.path; }

  static std::optional<Node> member(const Node& object, std::string_view key) {
    const auto it = object->find(key);
    if (it == object->end()) return std::nullopt;
    return Node{&*it, JsonLocator::appendKey(object.pointer, key),
                object.path.empty() ? std::string(key) : object.path + "." + std::string(key)};
  }
  static Node element(const Node& array, std::size_t index) {
    return Node{&(*array)[index], JsonLocator::appendIndex(array.pointer, index),
                array.path + "[" + std::to_string(index) + "]"};
  }
  // The first of `keys` that `object` has, else the object itself: where to
  // report a problem with a combination of values, some of them defaults.
  static Node firstOf(const Node& object, std::initializer_list<std::string_view> keys) {
    for (const std::string_view key : keys) {
      if (auto found = member(object, key)) return *found;
    }
    return object;
  }

  void expectObject(const Node& node, std::string_view example) const {
    if (!node->is_object()) {
      fail(node, name(node) + " must be an object, e.g. " + std::string(example) + "; got " + shown(*node));
    }
  }
  void expectArray(const Node& node, std::string_view what) const {
    if (!node->is_array()) {
      fail(node, name(node) + " must be an array [...] of " + std::string(what) + "; got " + shown(*node));
    }
  }

  // Rejects the unknown key that comes first in the text.
  void checkKeys(const Node& object, const Keys& known, const std::string& context = {}) const {
    std::optional<Node> first;
    TextPosition first_at;
    for (auto it = object->begin(); it != object->end(); ++it) {
      if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
      // path = the bare key, for the message below
      Node child{&it.value(), JsonLocator::appendKey(object.pointer, it.key()), it.key()};
      const TextPosition at = locator_.keyPosition(child.pointer);
      if (!first || at.line < first_at.line || (at.line == first_at.line && at.column < first_at.column)) {
        first = std::move(child);
        first_at = at;
      }
    }
    if (!first) return;
    failAtKey(*first, "unknown key " + inQuotes(first->path) + " in " + name(object) + context +
                          suggestion(first->path, known) + "; the accepted keys are " + join(known));
  }

  std::string string(const Node& node) const {
    if (!node->is_string()) fail(node, name(node) + " must be a string \"...\"; got " + shown(*node));
    return node->get<std::string>();
  }

  bool boolean(const Node& node) const {
    if (!node->is_boolean()) fail(node, name(node) + " must be true or false; got " + shown(*node));
    return node->get<bool>();
  }

  double real(const Node& node) const {
    if (!node->is_number()) fail(node, name(node) + " must be a number; got " + shown(*node));
    return node->get<double>();  // finite: the parser rejects numbers that overflow a double
  }

  float floating(const Node& node) const {
    const double value = real(node);
    if (!std::isfinite(value) || std::abs(value) > double(std::numeric_limits<float>::max())) {
      fail(node,
           name(node) + " must be a finite number that fits a float (|x| <= 3.4e38); got " + shown(*node));
    }
    return float(value);
  }

  // A number with lo <= x <= hi; `rule` says so in the message, e.g.
  // "[0, 128] (GL rejects other values with GL_INVALID_VALUE)".
  float floatIn(const Node& node, float lo, float hi, const std::string& rule) const {
    const float value = floating(node);
    if (!(value >= lo && value <= hi))
      fail(node, name(node) + " must be in " + rule + "; got " + shown(*node));
    return value;
  }

  int integer(const Node& node, int lo, int hi) const {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node->is_number_integer()) {
      const char* hint = node->is_number_float() ? " (written without a fraction or exponent)" : "";
      fail(node, name(node) + " must be an integer in " + range + hint + "; got " + shown(*node));
    }
    const bool in_range = node->is_number_unsigned()
                              ? node->get<std::uint64_t>() <= std::uint64_t(hi) &&
                                    std::int64_t(node->get<std::uint64_t>()) >= lo
                              : node->get<std::int64_t>() >= lo && node->get<std::int64_t>() <= hi;
    if (!in_range) fail(node, name(node) + " must be in " + range + "; got " + shown(*node));
    return int(node->get<std::int64_t>());
  }

  // An array of one of `sizes` numbers; `shape` describes it for the message.
  std::vector<float> floats(const Node& node, std::initializer_list<std::size_t> sizes,
                            std::string_view shape) const {
    if (!node->is_array() || std::find(sizes.begin(), sizes.end(), node->size()) == sizes.end()) {
      fail(node, name(node) + " must be " + std::string(shape) + "; got " + shown(*node));
    }
    std::vector<float> out;
    for (std::size_t i = 0; i < node->size(); ++i) out.push_back(floating(element(node, i)));
    return out;
  }

  Vec3 vec3(const Node& node) const {
    const auto v = floats(node, {3}, "an array of 3 numbers [x, y, z]");
    return {v[0], v[1], v[2]};
  }

  Color4 color(const Node& node) const {
    const auto v = floats(node, {3, 4}, "a color [r, g, b] or [r, g, b, a]");
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }

  template <class E>
  E choice(const Node& node, std::initializer_list<std::pair<std::string_view, E>> choices) const {
    Keys words;
    for (const auto& [word, value] : choices) words.push_back(word);
    if (!node->is_string()) {
      fail(node, name(node) + " must be one of " + join(words) + "; got " + shown(*node));
    }
    const std::string& text = node->template get_ref<const std::string&>();
    for (const auto& [word, value] : choices) {
      if (word == text) return value;
    }
    fail(node, "unknown " + name(node) + " " + shown(*node) + suggestion(text, words) +
                   "; the accepted values are " + join(words));
  }

  Camera parseCamera(const Node& node, float aspect) const;
  Object parseObject(const Node& node) const;
  std::string parseMesh(const Node& node, Object& object) const;
  Transform parseTransform(const Node& node) const;
  Material parseMaterial(const Node& node) const;
  void parseVertexColors(const Node& node, Object& object) const;
  Light parseLight(const Node& node, std::size_t index) const;
  TextureSpec parseTexture(const Node& node) const;
  Texture8 parseTextureImage(const Node& node, std::string& description,
                             textures::RowOrder order = textures::RowOrder::Texture2D) const;
  void parseTexcoords(const Node& node, Object& object) const;
  LightModel parseLightModel(const Node& node) const;
  Grading parseGrading(const Node& node, Grading base, bool allow_visibility = true) const;
  Tolerance parseTolerance(const Node& node, Tolerance base) const;

  // Adds `amount` to a scene-wide count (vertices_, texels_); fails at `node`
  // when that goes over `budget`. Generators are charged before they run.
  void spend(const Node& node, std::size_t& used, std::size_t amount, std::size_t budget, const char* what,
             const std::string& fix) const;

  fs::path file_;
  const JsonLocator& locator_;
  Grading defaults_;
  mutable std::size_t vertices_ = 0, texels_ = 0;
};

void Loader::spend(const Node& node, std::size_t& used, std::size_t amount, std::size_t budget, const char* what,
                   const std::string& fix) const {
  if (amount <= budget && used + amount <= budget) {
    used += amount;
    return;
  }
  fail(node, name(node) + " would bring the scene to " + std::to_string(used + amount) + " " + what +
                 ", more than the " + std::to_string(budget) + " a scene may have; " + fix);
}

const std::string kGlInvalid = " (GL rejects other values with GL_INVALID_VALUE)";

Scene Loader::load() const {
  const Node root{&locator_.root(), "", ""};
  if (!root->is_object()) {
    fail(root, "a scene file holds one JSON object, e.g. {\"objects\": [...]}; got " + shown(*root));
  }
  if (const std::string& duplicate = locator_.duplicateKey(); !duplicate.empty()) {
    const std::string parent = pathOfPointer(duplicate.substr(0, duplicate.rfind('/')));
    const std::string key = unescapeSegment(duplicate.substr(duplicate.rfind('/') + 1));
    const TextPosition at = locator_.keyPosition(duplicate);
    throw SceneError(file_, at.line, at.column,
                     "duplicate key " + inQuotes(key) + " in " +
                         (parent.empty() ? std::string("the scene") : parent) +
                         "; JSON keeps only the last one, so remove or rename one of them");
  }
  checkKeys(root, {"title", "description", "size", "pipeline", "shade_model", "specular_model", "background",
                   "background_cube_map", "camera", "objects", "lighting", "lights", "light_model", "grading"});

  Scene scene;
  scene.file = file_;
  scene.name = file_.stem().string();
  scene.exercise = exerciseOf(file_);
  if (auto n = member(root, "title")) scene.title = string(*n);
  if (auto n = member(root, "description")) scene.description = string(*n);
  if (auto n = member(root, "size")) {
    if (!n->value->is_array() || n->value->size() != 2) {
      fail(*n, "size must be [width, height] in pixels, e.g. [256, 256]; got " + shown(**n));
    }
    scene.width = integer(element(*n, 0), 1, kMaxSize);
    scene.height = integer(element(*n, 1), 1, kMaxSize);
  }
  if (auto n = member(root, "pipeline")) {
    scene.pipeline = choice<Pipeline>(
        *n, {{"gl", Pipeline::Gl}, {"gouraud", Pipeline::Gouraud}, {"phong", Pipeline::Phong}});
  }
  if (auto n = member(root, "shade_model")) {
    scene.shade_model = choice<ex01::ShadeModel>(
        *n, {{"smooth", ex01::ShadeModel::Smooth}, {"flat", ex01::ShadeModel::Flat}});
  }
  if (auto n = member(root, "specular_model")) {
    scene.specular_model = choice<ex02::SpecularModel>(
        *n, {{"blinn", ex02::SpecularModel::Blinn}, {"phong", ex02::SpecularModel::Phong}});
  }
  if (auto n = member(root, "background")) scene.background = color(*n);

  const float aspect = float(scene.width) / float(scene.height);
  scene.camera.aspect = aspect;
  if (auto n = member(root, "camera")) scene.camera = parseCamera(*n, aspect);

  if (auto n = member(root, "objects")) {
    expectArray(*n, "objects, e.g. [{\"mesh\": {\"kind\": \"cube\"}}]");
    for (std::size_t i = 0; i < n->value->size(); ++i) scene.objects.push_back(parseObject(element(*n, i)));
  }

  if (auto n = member(root, "background_cube_map")) {
    if (!n->value->is_array() || n->value->size() != 6)
      fail(*n, "background_cube_map must list 6 square images in GL's face order +X, -X, +Y, -Y, +Z, -Z");
    if (scene.camera.projection != Camera::Projection::Perspective)
      fail(*n, "a cube-map background needs a perspective camera: it is looked up by the viewing direction");
    std::array<Texture8, 6> faces;
    for (std::size_t f = 0; f < 6; ++f) {
      std::string unused;
      faces[f] = parseTextureImage(element(*n, f), unused, textures::RowOrder::CubeFace);
      if (faces[f].width != faces[f].height || faces[f].width != faces[0].width)
        fail(element(*n, f), "cube-map faces must be square and all the same size; this one is " +
                                 std::to_string(faces[f].width) + "x" + std::to_string(faces[f].height));
    }
    scene.background_cube_map = std::move(faces);
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const Node object = element(*member(root, "objects"), i);
    if (o.texture && scene.pipeline == Pipeline::Gouraud)
      fail(*member(object, "texture"), "textures are sampled by GL (\"gl\") or by your sampler per pixel "
                                       "(\"phong\"); the gouraud pipeline has no texturing");
    if (o.sphere_mapping && scene.pipeline != Pipeline::Phong)
      fail(*member(object, "texcoords"), "\"texcoords\": \"sphere\" maps every pixel with your sphereMapping, "
                                         "so it needs \"pipeline\": \"phong\"");
  }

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
  if (scene.pipeline == Pipeline::Gouraud && !scene.lighting) {
    fail(*member(root, "pipeline"),
         "the gouraud pipeline shades every vertex with your shade() (exercise 02), so the scene needs "
         "\"lights\"; an unlit scene uses \"gl\" or \"phong\"");
  }
  if (auto n = member(root, "light_model")) scene.light_model = parseLightModel(*n);
  scene.grading = defaults_;
  if (auto n = member(root, "grading")) scene.grading = parseGrading(*n, defaults_);
  return scene;
}

Grading Loader::loadGradingDefaults() const {
  const Node root{&locator_.root(), "", ""};
  expectObject(root, "{\"grading\": {\"points\": 1, \"tolerance\": {\"channel_threshold\": 1}}}");
  checkKeys(root, {"about", "grading"});
  if (auto n = member(root, "about")) (void)string(*n);
  if (auto n = member(root, "grading")) return parseGrading(*n, Grading{}, false);
  return Grading{};
}

Camera Loader::parseCamera(const Node& node, float aspect) const {
  expectObject(node, "{\"projection\": \"perspective\", \"eye\": [0, 0, 5]}");
  checkKeys(node,
            {"projection", "left", "right", "bottom", "top", "near", "far", "fovy", "eye", "target", "up"});
  Camera camera;
  camera.aspect = aspect;
  if (auto n = member(node, "projection")) {
    camera.projection = choice<Camera::Projection>(*n, {{"orthographic", Camera::Projection::Orthographic},
                                                        {"perspective", Camera::Projection::Perspective}});
  }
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
      fail(firstOf(node, {"fovy"}), "camera.fovy must be in (0, 180) degrees; got " + number(camera.fovy));
    }
    if (!(camera.near > 0)) {
      fail(firstOf(node, {"near"}),
           "camera.near must be > 0 for a perspective camera "
           "(it is the distance to the near plane); got " +
               number(camera.near));
    }
    if (!(camera.far > camera.near)) {
      fail(firstOf(node, {"far", "near"}), "camera.far must be greater than camera.near (" +
                                               number(camera.near) + "); got " + number(camera.far));
    }
  } else {
    const auto differ = [&](float a, float b, const char* key_a, const char* key_b) {
      if (a != b) return;
      fail(firstOf(node, {key_b, key_a}), std::string("camera.") + key_a + " and camera." + key_b +
                                              " must differ (glOrtho gives GL_INVALID_VALUE "
                                              "otherwise); both are " +
                                              number(a));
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
             vector(camera.eye));
  }
  const float up_length = glm::length(camera.up);
  if (!(up_length > 0) || glm::length(glm::cross(glm::normalize(forward), camera.up)) <= 1e-6f * up_length) {
    fail(firstOf(node, {"up"}), "camera.up " + vector(camera.up) +
                                    " must be nonzero and not parallel to the view direction "
                                    "target - eye " +
                                    vector(forward) + ", e.g. [0, 1, 0]");
  }
  return camera;
}

Object Loader::parseObject(const Node& node) const {
  expectObject(node, "{\"mesh\": {\"kind\": \"cube\"}, \"color\": [1, 0, 0]}");
  checkKeys(node, {"mesh", "transform", "material", "color", "colors", "colors_ub", "draw", "normals", "texture",
                   "texcoords"});
  Object object;
  if (auto n = member(node, "texture")) object.texture = parseTexture(*n);
  if (auto n = member(node, "normals")) {
    object.normals = choice<NormalSource>(
        *n, {{"mesh", NormalSource::Mesh}, {"face", NormalSource::Face}, {"smooth", NormalSource::Smooth}});
  }
  if (auto n = member(node, "draw")) {
    object.draw = choice<GlDraw>(*n, {{"parallelogram", GlDraw::Parallelogram},
                                      {"colored_mesh_3f", GlDraw::ColoredMesh3f},
                                      {"colored_mesh_3ub", GlDraw::ColoredMesh3ub}});
  }
  if (auto n = member(node, "color")) object.color = color(*n);
  if (auto n = member(node, "mesh")) {
    const std::string kind = parseMesh(*n, object);
    if (object.draw == GlDraw::Parallelogram && kind != "parallelogram") {
      fail(*n, name(node) +
                   " has \"draw\": \"parallelogram\", which always draws the lecture's "
                   "parallelogram, so its mesh must be {\"kind\": \"parallelogram\"} or "
                   "left out; got kind " +
                   inQuotes(kind));
    }
  } else if (object.draw == GlDraw::Parallelogram) {
    object.mesh = meshes::parallelogram();
    object.mesh_description = "parallelogram";
  } else {
    fail(node, name(node) + " needs a \"mesh\", e.g. \"mesh\": {\"kind\": \"cube\"}");
  }
  if (auto n = member(node, "transform")) object.transform = parseTransform(*n);
  if (auto n = member(node, "material")) object.material = parseMaterial(*n);
  parseVertexColors(node, object);
  if (auto n = member(node, "texcoords")) parseTexcoords(*n, object);
  if (object.texture && object.mesh.texcoords.empty() && !object.sphere_mapping)
    fail(*member(node, "texture"), name(node) + " has a texture but its mesh (" + object.mesh_description +
                                       ") has no texture coordinates");
  return object;
}

// "texcoords": "sphere" (per pixel, the student's sphereMapping) or
// {"scale": [sx, st], "offset": [os, ot]}: st' = st * scale + offset, e.g. to
// run coordinates from -1 to 2 and show the wrap modes.
void Loader::parseTexcoords(const Node& node, Object& object) const {
  if (node->is_string()) {
    if (string(node) != "sphere")
      fail(node, "texcoords must be \"sphere\" or {\"scale\": [sx, st], \"offset\": [os, ot]}");
    object.sphere_mapping = true;
    return;
  }
  expectObject(node, "{\"scale\": [3, 3], \"offset\": [-1, -1]}");
  checkKeys(node, {"scale", "offset"});
  Vec2 scale(1), offset(0);
  if (auto n = member(node, "scale")) { const auto v = floats(*n, {2}, "[sx, st]"); scale = {v[0], v[1]}; }
  if (auto n = member(node, "offset")) { const auto v = floats(*n, {2}, "[os, ot]"); offset = {v[0], v[1]}; }
  for (Vec2& st : object.mesh.texcoords) st = st * scale + offset;
}

// The texture and GL's sampler state; every key optional except "image".
TextureSpec Loader::parseTexture(const Node& node) const {
  expectObject(node, "{\"image\": {\"generator\": \"checkerboard\"}, \"mag\": \"nearest\"}");
  checkKeys(node, {"image", "rescale_to_power_of_two", "mipmaps", "mag", "min", "wrap", "border", "env"});
  TextureSpec t;
  const auto image = member(node, "image");
  if (!image) fail(node, name(node) + " needs an \"image\": {\"file\": ...} or {\"generator\": ...}");
  t.image = parseTextureImage(*image, t.description);
  if (auto n = member(node, "rescale_to_power_of_two")) t.rescale_to_power_of_two = boolean(*n);
  if (auto n = member(node, "mipmaps")) t.mipmaps = boolean(*n);
  if (auto n = member(node, "mag"))
    t.sampler.mag = choice<Filter>(*n, {{"nearest", Filter::Nearest}, {"linear", Filter::Linear}});
  if (auto n = member(node, "min")) {
    using P = std::pair<Filter, MipFilter>;
    const P p = choice<P>(*n, {{"nearest", {Filter::Nearest, MipFilter::None}},
                               {"linear", {Filter::Linear, MipFilter::None}},
                               {"nearest_mipmap_nearest", {Filter::Nearest, MipFilter::Nearest}},
                               {"linear_mipmap_nearest", {Filter::Linear, MipFilter::Nearest}},
                               {"nearest_mipmap_linear", {Filter::Nearest, MipFilter::Linear}},
                               {"linear_mipmap_linear", {Filter::Linear, MipFilter::Linear}}});
    t.sampler.min = p.first;
    t.sampler.mip = p.second;
  }
  if (auto n = member(node, "wrap")) {
    auto mode = [&](const Node& m) {
      return choice<WrapMode>(m, {{"repeat", WrapMode::Repeat}, {"clamp_to_edge", WrapMode::ClampToEdge},
                                  {"mirrored_repeat", WrapMode::MirroredRepeat},
                                  {"clamp_to_border", WrapMode::ClampToBorder}});
    };
    if ((*n)->is_array()) {
      if ((*n)->size() != 2) fail(*n, "wrap must be one mode or [mode_s, mode_t]");
      t.sampler.wrap_s = mode(element(*n, 0));
      t.sampler.wrap_t = mode(element(*n, 1));
    } else {
      t.sampler.wrap_s = t.sampler.wrap_t = mode(*n);
    }
  }
  if (auto n = member(node, "border")) t.sampler.border = color(*n);
  if (auto n = member(node, "env"))
    t.env = choice<EnvMode>(*n, {{"modulate", EnvMode::Modulate}, {"replace", EnvMode::Replace},
                                 {"decal", EnvMode::Decal}});
  return t;
}

// {"file": "path"} (relative to the scene's folder, or absolute) or
// {"generator": "checkerboard" | "uv_grid" | "gradient", "size": [w, h], ...}.
Texture8 Loader::parseTextureImage(const Node& node, std::string& description, textures::RowOrder order) const {
  expectObject(node, "{\"generator\": \"checkerboard\", \"size\": [64, 64], \"squares\": 8}");
  checkKeys(node, {"file", "generator", "size", "squares", "cells", "colors"});
  if (auto f = member(node, "file")) {
    const std::string given = string(*f);
    const fs::path path = fs::path(given).is_absolute() ? fs::path(given) : file_.parent_path() / given;
    std::error_code error;
    if (given.empty() || !fs::exists(path, error))
      fail(*f, "cannot find the texture image " + inQuotes(given) + " (looked for " + inQuotes(path.string()) +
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
  enum class Gen { Checkerboard, UvGrid, Gradient };
  const Gen gen = choice<Gen>(*g, {{"checkerboard", Gen::Checkerboard}, {"uv_grid", Gen::UvGrid},
                                   {"gradient", Gen::Gradient}});
  int w = 64, h = 64;
  if (auto n = member(node, "size")) {
    if (!(*n)->is_array() || (*n)->size() != 2) fail(*n, "size must be [width, height] in texels");
    w = integer(element(*n, 0), 1, 4096);
    h = integer(element(*n, 1), 1, 4096);
  }
  Color4 a(1), b(0, 0, 0, 1);
  if (auto n = member(node, "colors")) {
    if (!(*n)->is_array() || (*n)->size() != 2) fail(*n, "colors must be two colors [[r, g, b], [r, g, b]]");
    a = color(element(*n, 0));
    b = color(element(*n, 1));
  }
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  spend(member(node, "size") ? *member(node, "size") : node, texels_, std::size_t(w) * std::size_t(h),
        kMaxSceneTexels, "texels", "make the textures smaller");
  switch (gen) {
    case Gen::Checkerboard: {
      const int squares = member(node, "squares") ? integer(*member(node, "squares"), 1, 4096) : 8;
      description = "checkerboard " + size;
      return textures::checkerboard(w, h, squares, a, b);
    }
    case Gen::UvGrid: {
      const int cells = member(node, "cells") ? integer(*member(node, "cells"), 1, 4096) : 8;
      description = "uv grid " + size;
      return textures::uvGrid(w, h, cells);
    }
    case Gen::Gradient: description = "gradient " + size; return textures::gradient(w, h, a, b);
  }
  return {};
}

std::string Loader::parseMesh(const Node& node, Object& object) const {
  expectObject(node, "{\"kind\": \"sphere\", \"stacks\": 16, \"slices\": 32}");
  enum class Kind { Parallelogram, Triangle, Quad, Polygon, Cube, Sphere, Plane, Torus, Obj };
  const auto kind_node = member(node, "kind");
  const std::initializer_list<std::pair<std::string_view, Kind>> kinds = {
      {"parallelogram", Kind::Parallelogram},
      {"triangle", Kind::Triangle},
      {"quad", Kind::Quad},
      {"polygon", Kind::Polygon},
      {"cube", Kind::Cube},
      {"sphere", Kind::Sphere},
      {"plane", Kind::Plane},
      {"torus", Kind::Torus},
      {"obj", Kind::Obj}};
  if (!kind_node) {
    Keys words;
    for (const auto& [word, value] : kinds) words.push_back(word);
    fail(node, name(node) + " needs a \"kind\": one of " + join(words));
  }
  const Kind kind = choice<Kind>(*kind_node, kinds);
  const std::string kind_name = kind_node->value->get<std::string>();
  const std::string context = " (a mesh of kind " + inQuotes(kind_name) + ")";

  const auto count = [&](std::string_view key, int fallback, int min) {
    const auto n = member(node, key);
    return n ? integer(*n, min, kMaxCount) : fallback;
  };
  const auto required = [&](std::string_view key, const std::string& what) {
    if (!member(node, key)) {
      fail(node, name(node) + " of kind " + inQuotes(kind_name) + " needs " + inQuotes(key) + ": " + what);
    }
  };

  Mesh mesh;
  std::string description = kind_name;
  std::string problem;  // what a throwing generator or loader said
  std::size_t planned = 0;  // the vertices a generator will make, checked before it runs
  const std::string fewer = "use fewer stacks, slices, rings, sides or cells (or fewer objects)";
  try {
    switch (kind) {
      case Kind::Parallelogram:
      case Kind::Triangle:
      case Kind::Quad:
      case Kind::Cube:
        checkKeys(node, {"kind"}, context);
        mesh = kind == Kind::Parallelogram ? meshes::parallelogram()
               : kind == Kind::Triangle    ? meshes::triangle()
               : kind == Kind::Quad        ? meshes::quad()
                                           : meshes::cube();
        break;
      case Kind::Polygon: {
        checkKeys(node, {"kind", "sides"}, context);
        required("sides", "an integer in [3, " + std::to_string(kMaxCount) + "]");
        const int sides = count("sides", 0, 3);
        description += " " + std::to_string(sides);
        mesh = meshes::polygon(sides);
        break;
      }
      case Kind::Sphere: {
        checkKeys(node, {"kind", "stacks", "slices"}, context);
        const int stacks = count("stacks", 16, 2), slices = count("slices", 32, 3);
        planned = std::size_t(stacks + 1) * std::size_t(slices + 1);
        description += " " + std::to_string(stacks) + "x" + std::to_string(slices);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::uvSphere(stacks, slices);
        break;
      }
      case Kind::Plane: {
        checkKeys(node, {"kind", "nx", "ny"}, context);
        const int nx = count("nx", 1, 1), ny = count("ny", 1, 1);
        planned = std::size_t(nx + 1) * std::size_t(ny + 1);
        description += " " + std::to_string(nx) + "x" + std::to_string(ny);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::plane(nx, ny);
        break;
      }
      case Kind::Torus: {
        checkKeys(node, {"kind", "major_radius", "minor_radius", "rings", "sides"}, context);
        float major = 1, minor = 0.25f;
        if (auto n = member(node, "minor_radius")) {
          minor = floating(*n);
          if (!(minor > 0)) fail(*n, n->path + " must be > 0; got " + shown(**n));
        }
        if (auto n = member(node, "major_radius")) major = floating(*n);
        if (!(major > minor)) {
          fail(firstOf(node, {"major_radius", "minor_radius"}),
               name(node) + ".major_radius (" + number(major) + ") must be greater than minor_radius (" +
                   number(minor) + ")");
        }
        const int rings = count("rings", 32, 3), sides = count("sides", 16, 3);
        planned = std::size_t(rings + 1) * std::size_t(sides + 1);
        description += " R=" + number(major) + " r=" + number(minor) + " " + std::to_string(rings) + "x" +
                       std::to_string(sides);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::torus(major, minor, rings, sides);
        break;
      }
      case Kind::Obj: {
        checkKeys(node, {"kind", "file"}, context);
        required("file", "the OBJ file's path, relative to the scene file's folder");
        const Node file_node = *member(node, "file");
        const std::string relative = string(file_node);
        const fs::path path = file_.parent_path() / relative;
        // Meshes come from the scene's folder (or below it) only; loadObj also
        // checks where symbolic links lead, for the OBJ and its .mtl files.
        const fs::path given(relative);
        if (given.is_absolute() || std::find(given.begin(), given.end(), "..") != given.end()) {
          fail(file_node, "the OBJ file " + inQuotes(relative) + " must be inside the scene file's folder: " +
                              "give a relative path without '..', e.g. \"models/bunny.obj\"");
        }
        std::error_code error;
        if (relative.empty() || !fs::exists(path, error)) {
          fail(file_node, "cannot find the OBJ file " + inQuotes(relative) + " (looked for " +
                              inQuotes(path.string()) + "); the path is relative to the scene file's folder");
        }
        description = relative;
        mesh = meshes::loadObj(path, file_.parent_path().empty() ? fs::path(".") : file_.parent_path());
        break;
      }
    }
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& error) {
    problem = error.what();
  }
  if (!problem.empty()) fail(node, "cannot make the mesh " + inQuotes(description) + ": " + problem);
  // Charged as made (an OBJ, the small fixed meshes), less what was charged before.
  if (mesh.positions.size() > planned)
    spend(node, vertices_, mesh.positions.size() - planned, kMaxSceneVertices, "vertices", fewer);

  if (mesh.positions.empty() || mesh.indices.empty()) {
    fail(node, "the mesh " + inQuotes(description) + " has no vertices or no faces");
  }
  for (const std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions.size()) {
      fail(node, "the mesh " + inQuotes(description) + " has a vertex index out of range");
    }
  }
  object.mesh = std::move(mesh);
  object.mesh_description = std::move(description);
  return kind_name;
}

Transform Loader::parseTransform(const Node& node) const {
  expectObject(node, "{\"translate\": [0, 0, -5], \"rotate\": [45, 0, 1, 0], \"scale\": 2}");
  checkKeys(node, {"translate", "rotate", "scale"});
  Transform transform;
  if (auto n = member(node, "translate")) transform.translate = vec3(*n);
  if (auto n = member(node, "rotate")) {
    const auto v = floats(*n, {4}, "[degrees, axis x, axis y, axis z], e.g. [45, 0, 0, 1]");
    transform.rotate_degrees = v[0];
    transform.rotate_axis = {v[1], v[2], v[3]};
    if (transform.rotate_axis == Vec3(0, 0, 0)) {
      fail(*n, n->path + " has the axis (0, 0, 0); give a nonzero axis, e.g. [" + number(v[0]) +
                   ", 0, 0, 1] to rotate about z");
    }
  }
  if (auto n = member(node, "scale")) {
    if (n->value->is_number()) {
      transform.scale = Vec3(floating(*n));
    } else {
      const auto v = floats(*n, {3}, "a number (a uniform scale) or an array of 3 numbers [x, y, z]");
      transform.scale = {v[0], v[1], v[2]};
    }
  }
  return transform;
}

Material Loader::parseMaterial(const Node& node) const {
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

void Loader::parseVertexColors(const Node& node, Object& object) const {
  const auto floats_node = member(node, "colors");
  const auto bytes_node = member(node, "colors_ub");
  const std::size_t vertices = object.mesh.positions.size();
  if (floats_node && bytes_node) {
    failAtKey(*bytes_node, name(node) + " gives both \"colors\" and \"colors_ub\"; keep one of them");
  }
  const auto checkCount = [&](const Node& list, const char* example) {
    expectArray(list, std::string("colors, one per mesh vertex, e.g. ") + example);
    if (list->size() != vertices) {
      fail(list, list.path + " has " + std::to_string(list->size()) +
                     (list->size() == 1 ? " color" : " colors") + ", but the mesh " +
                     inQuotes(object.mesh_description) + " has " + std::to_string(vertices) +
                     " vertices; give exactly one color per vertex");
    }
  };
  if (floats_node) {
    checkCount(*floats_node, "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]");
    object.mesh.colors.clear();
    for (std::size_t i = 0; i < vertices; ++i) object.mesh.colors.push_back(color(element(*floats_node, i)));
  } else if (bytes_node) {
    checkCount(*bytes_node, "[[255, 0, 0], [0, 255, 0], [0, 0, 255]]");
    object.mesh.colors.clear();
    for (std::size_t i = 0; i < vertices; ++i) {
      const Node entry = element(*bytes_node, i);
      if (!entry->is_array() || entry->size() != 3) {
        fail(entry,
             entry.path + " must be [r, g, b] with integers in [0, 255] (glColor3ub); got " + shown(*entry));
      }
      Color4 c{0, 0, 0, 1};
      for (std::size_t k = 0; k < 3; ++k) c[int(k)] = float(integer(element(entry, k), 0, 255)) / 255.0f;
      object.mesh.colors.push_back(c);
    }
  } else {
    object.mesh.colors.assign(vertices, object.color);
  }
}

Light Loader::parseLight(const Node& node, std::size_t index) const {
  expectObject(node, "{\"position\": [0, 0, 1, 0], \"diffuse\": [1, 1, 1]}");
  checkKeys(node, {"kind", "position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                   "spot_cutoff", "attenuation"});
  Light light;
  if (index == 0) light.diffuse = light.specular = Color4(1, 1, 1, 1);  // GL_LIGHT0's defaults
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
      const Node term = element(*n, i);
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
    enum class Kind { Directional, Point, Spot };
    const Kind kind = choice<Kind>(*n, {{"directional", Kind::Directional}, {"point", Kind::Point}, {"spot", Kind::Spot}});
    const bool at_infinity = light.position.w == 0;
    const bool spot = light.spot_cutoff != 180;
    if (kind == Kind::Directional && (!at_infinity || spot))
      fail(*n, "a directional light needs \"position\" with w = 0 and no \"spot_cutoff\"; got w = " +
                   std::to_string(light.position.w));
    if (kind == Kind::Point && (at_infinity || spot))
      fail(*n, "a point light needs \"position\" with w != 0 (e.g. [1, 2, 3, 1]) and no \"spot_cutoff\"");
    if (kind == Kind::Spot && (at_infinity || !spot))
      fail(*n, "a spot light needs \"position\" with w != 0 and a \"spot_cutoff\" in [0, 90]");
  }
  return light;
}

LightModel Loader::parseLightModel(const Node& node) const {
  expectObject(node, "{\"ambient\": [0.2, 0.2, 0.2], \"local_viewer\": true}");
  checkKeys(node, {"ambient", "local_viewer", "two_side"});
  LightModel model;
  if (auto n = member(node, "ambient")) model.ambient = color(*n);
  if (auto n = member(node, "local_viewer")) model.local_viewer = boolean(*n);
  if (auto n = member(node, "two_side")) model.two_side = boolean(*n);
  return model;
}

Grading Loader::parseGrading(const Node& node, Grading grading, bool allow_visibility) const {
  expectObject(node, "{\"points\": 2, \"tolerance\": {\"channel_threshold\": 2}}");
  if (allow_visibility) {
    checkKeys(node, {"points", "visibility", "tolerance"});
  } else {
    checkKeys(node, {"points", "tolerance"});
  }
  if (auto n = member(node, "points")) {
    grading.points = real(*n);
    if (!(grading.points > 0)) fail(*n, n->path + " must be > 0; got " + shown(**n));
  }
  if (auto n = member(node, "visibility")) {
    grading.visibility =
        choice<Visibility>(*n, {{"public", Visibility::Public}, {"hidden", Visibility::Hidden}});
  }
  if (auto t = member(node, "tolerance")) grading.tolerance = parseTolerance(*t, grading.tolerance);
  return grading;
}

Tolerance Loader::parseTolerance(const Node& node, Tolerance tolerance) const {
  expectObject(node, "{\"channel_threshold\": 2, \"max_failing_fraction\": 0.001, \"why\": \"...\"}");
  checkKeys(node, {"channel_threshold", "position_tolerance", "max_failing_fraction", "max_rmse",
                   "zero_credit_fraction", "why"});
  const auto share = [&](const Node& n) {
    const double fraction = real(n);
    if (!(fraction >= 0 && fraction <= 1)) {
      fail(n, n.path + " must be in [0, 1] (a share of the pixels); got " + shown(*n));
    }
    return fraction;
  };
  if (auto n = member(node, "channel_threshold")) tolerance.channel_threshold = integer(*n, 0, 255);
  if (auto n = member(node, "position_tolerance")) tolerance.position_tolerance = integer(*n, 0, 4);
  if (auto n = member(node, "max_failing_fraction")) tolerance.max_failing_fraction = share(*n);
  if (auto n = member(node, "zero_credit_fraction")) tolerance.zero_credit_fraction = share(*n);
  if (auto n = member(node, "max_rmse")) {
    tolerance.max_rmse = real(*n);
    if (!(tolerance.max_rmse > 0 && tolerance.max_rmse <= 255)) {
      fail(*n, n->path + " must be in (0, 255] (8-bit steps); got " + shown(**n));
    }
  }
  if (auto n = member(node, "why")) tolerance.why = string(*n);
  if (tolerance.zero_credit_fraction < tolerance.max_failing_fraction) {
    fail(node, name(node) + ": zero_credit_fraction (" + std::to_string(tolerance.zero_credit_fraction) +
                   ") must be at least max_failing_fraction (" + std::to_string(tolerance.max_failing_fraction) +
                   "): partial credit falls from the second to the first");
  }
  return tolerance;
}

}  // namespace

namespace {

JsonLocator parseJsonFile(const fs::path& file, const char* what) {
  std::error_code error;
  if (fs::is_directory(file, error)) {
    throw SceneError(file, 0, 0, std::string("this is a folder; give the path of a ") + what + " (.json)");
  }
  std::string text;
  try {
    text = detail::readBoundedFile(file, kMaxJsonFileBytes);
  } catch (const detail::BoundedReadError& e) {
    throw SceneError(file, 0, 0,
                     e.reason == detail::BoundedReadError::Reason::Missing ? std::string("no such ") + what : e.what());
  }
  try {
    return JsonLocator(std::move(text));
  } catch (const detail::JsonSyntaxError& syntax) {
    throw SceneError(file, syntax.position().line, syntax.position().column,
                     std::string("invalid JSON: ") + syntax.what());
  }
}

}  // namespace

fs::path gradingDefaultsFile(const fs::path& scene_file) {
  // <root>/{exercises|solutions}/NN_name/scenes/x.json -> <root>/exercises/NN_name/grading.json
  const fs::path exercise_dir = scene_file.parent_path().parent_path();
  return exercise_dir.parent_path().parent_path() / "exercises" / exercise_dir.filename() / "grading.json";
}

Grading loadGradingDefaults(const fs::path& file) {
  std::error_code error;
  if (!fs::exists(file, error)) return Grading{};
  const JsonLocator locator = parseJsonFile(file, "grading defaults file");
  return Loader(file, locator).loadGradingDefaults();
}

Scene loadScene(const std::filesystem::path& file) {
  const JsonLocator locator = parseJsonFile(file, "scene file");
  return Loader(file, locator, loadGradingDefaults(gradingDefaultsFile(file))).load();
}

}  // namespace shadelab

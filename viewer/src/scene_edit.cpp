#include "scene_edit.h"

#include "shadelab/scene_names.h"
#include "shadelab/scene_writer.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace shadelab::viewer {

namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// "objects[2]" -> ("objects", 2); "material" -> ("material", nullopt).
struct Segment {
  std::string name;
  std::optional<std::size_t> index;
};

Segment parseSegment(const std::string& text, const std::string& key) {
  const auto open = text.find('[');
  if (open == std::string::npos) return {text, std::nullopt};
  if (text.back() != ']') throw SettingError("--set " + key + ": unbalanced [ ] in the key");
  const std::string digits = text.substr(open + 1, text.size() - open - 2);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw SettingError("--set " + key + ": the index in [ ] must be a number, e.g. lights[0]");
  return {text.substr(0, open), std::size_t(std::stoul(digits))};
}

// The text after '=' as JSON: numbers separated by commas become a number or an
// array, true/false (or 1/0) a boolean where the field is one, anything else a
// string. Whether the field takes it is the scene schema's to say.
class Value {
 public:
  enum class Shape { Word, Number, List, Boolean };

  Value(std::string key, std::string text) : key_(std::move(key)), text_(std::move(text)) {}

  Json json(Shape shape) const {
    if (shape == Shape::Boolean) {
      if (text_ == "true" || text_ == "1") return true;
      if (text_ == "false" || text_ == "0") return false;
      return text_;
    }
    if (shape == Shape::Word) return text_;
    Json list = Json::array();
    for (const std::string& part : split(text_, ',')) {
      const std::string t = trim(part);
      const Json number = Json::parse(t, nullptr, false);
      if (t.empty() || !number.is_number()) return text_;
      list.push_back(number);
    }
    if (shape == Shape::Number && list.size() == 1) return list[0];
    return list;
  }
  const std::string& text() const { return text_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw SettingError("--set " + key_ + "=" + text_ + ": " + key_ + " " + what);
  }
  [[noreturn]] void refused(const std::string& schema_message) const {
    throw SettingError("--set " + key_ + "=" + text_ + ": " + schema_message);
  }

 private:
  std::string key_, text_;
};

using Shape = Value::Shape;

// The fields --set edits, with the shape of their values.
struct Field {
  std::string_view name;
  Shape shape;
};
constexpr Field kTopFields[] = {{"pipeline", Shape::Word}, {"specular_model", Shape::Word}, {"size", Shape::List}};
constexpr Field kMaterialFields[] = {{"ambient", Shape::List},  {"diffuse", Shape::List},
                                     {"specular", Shape::List}, {"emission", Shape::List},
                                     {"shininess", Shape::Number}};
constexpr Field kLightFields[] = {{"ambient", Shape::List},        {"diffuse", Shape::List},
                                  {"specular", Shape::List},       {"position", Shape::List},
                                  {"spot_direction", Shape::List}, {"spot_exponent", Shape::Number},
                                  {"spot_cutoff", Shape::Number},  {"attenuation", Shape::List}};
constexpr Field kLightModelFields[] = {
    {"ambient", Shape::List}, {"local_viewer", Shape::Boolean}, {"two_side", Shape::Boolean}};
constexpr Field kCameraFields[] = {
    {"eye", Shape::List}, {"target", Shape::List}, {"up", Shape::List}, {"fovy", Shape::Number}};

// "a, b or c" of the fields' names.
template <std::size_t N>
std::string listed(const Field (&fields)[N]) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(fields[i].name);
  return out;
}

// The field's value as JSON, or a message naming the fields there are.
template <std::size_t N>
Json fieldValue(const Field (&fields)[N], const std::string& field, const Value& v, const char* what) {
  for (const Field& f : fields) {
    if (f.name == field) return v.json(f.shape);
  }
  v.fail(std::string("is not ") + what + "; use " + listed(fields));
}

// The indices a segment selects ("lights": all of them, "lights[1]": one).
std::vector<std::size_t> selected(std::size_t count, const Segment& segment, const Value& v, const char* what) {
  if (segment.index) {
    if (*segment.index >= count)
      v.fail(std::string("names ") + what + " " + std::to_string(*segment.index) + ", but the scene has " +
             std::to_string(count));
    return {*segment.index};
  }
  if (count == 0) v.fail(std::string("applies to every ") + what + ", but the scene has none");
  std::vector<std::size_t> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = i;
  return all;
}

// Puts the setting into the scene's JSON (as the writer writes it).
void edit(Json& doc, const Scene& scene, const std::string& key, const Value& v) {
  std::vector<Segment> path;
  for (const std::string& part : split(key, '.')) path.push_back(parseSegment(part, key));
  const auto field = [&](std::size_t n) -> const std::string& {
    if (path.size() != n + 1) v.fail("is not a known key; " + settingsHelp());
    return path[n].name;
  };
  const std::string& head = path[0].name;
  if (path.size() == 1 && !path[0].index && std::any_of(std::begin(kTopFields), std::end(kTopFields),
                                                        [&](const Field& f) { return f.name == head; })) {
    doc[head] = fieldValue(kTopFields, head, v, "a scene field");
    if (head == "pipeline") {
      const auto allowed = allowedPipelines(scene);
      const auto wanted = scene_names::valueOf(scene_names::kPipelines, v.text());
      if (wanted && std::find(allowed.begin(), allowed.end(), *wanted) == allowed.end())
        v.fail("cannot be " + v.text() + " for this scene (gouraud needs lights and no texture; sphere-mapped "
               "texture coordinates need phong)");
    }
  } else if ((head == "material" && !path[0].index) || (head == "objects" && path.size() == 3 &&
                                                         path[1].name == "material")) {
    const std::string& f = field(head == "material" ? 1 : 2);
    const Json value = fieldValue(kMaterialFields, f, v, "a material field");
    for (const std::size_t i : selected(scene.objects.size(), head == "material" ? Segment{} : path[0], v, "object"))
      doc["objects"][i]["material"][f] = value;
  } else if (head == "lights" || (head == "light" && !path[0].index)) {
    const std::string& f = field(1);
    const Json value = fieldValue(kLightFields, f, v, "a light field");
    for (const std::size_t i : selected(scene.lights.size(), path[0], v, "light")) {
      doc["lights"][i][f] = value;
      doc["lights"][i].erase("kind");  // the writer names the kind the new values make
    }
  } else if (head == "light_model") {
    const std::string& f = field(1);
    doc["light_model"][f] = fieldValue(kLightModelFields, f, v, "a light_model field");
  } else if (head == "camera") {
    const std::string& f = field(1);
    doc["camera"][f] = fieldValue(kCameraFields, f, v, "an editable camera field");
  } else {
    v.fail("is not a known key; " + settingsHelp());
  }
}

}  // namespace

const char* toString(Pipeline pipeline) { return scene_names::nameOf(scene_names::kPipelines, pipeline).data(); }

std::vector<Pipeline> allowedPipelines(const Scene& scene) {
  const bool textured = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.texture.has_value() || texGen(o) != TexGenMode::None; });
  const bool sphere = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.texcoords_from == TexcoordSource::LatLong; });
  std::vector<Pipeline> out;
  if (usesLooks(scene)) return {Pipeline::Gl};  // the framework lights looks, in GL (docs/scenes.md)
  if (!sphere) out.push_back(Pipeline::Gl);
  if (!sphere && !textured && scene.lighting) out.push_back(Pipeline::Gouraud);
  out.push_back(Pipeline::Phong);
  return out;
}

// The setting goes into the scene as written, and the scene is read back: the
// schema checks the value, with the same rules and messages as a scene file.
void applySetting(Scene& target, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw SettingError("--set " + assignment + ": write key=value, e.g. material.shininess=20");
  const std::string key = trim(assignment.substr(0, equals));
  const Value v(key, trim(assignment.substr(equals + 1)));
  Json doc = sceneJson(target, target.file);
  edit(doc, target, key, v);
  Scene edited;
  try {
    edited = loadSceneText(target.file, doc.dump(2));
  } catch (const SceneError& e) {
    v.refused(e.message());
  }
  // Not a GL rule but the viewer's: it never turns a directional light into a spotlight.
  const auto directionalSpot = [](const Light& l) { return l.position.w == 0 && l.spot_cutoff != 180; };
  for (std::size_t i = 0; i < edited.lights.size(); ++i) {
    if (directionalSpot(edited.lights[i]) && !directionalSpot(target.lights[i]))
      v.fail("would make a directional light (w = 0) a spotlight; GL spotlights need w != 0");
  }
  target = std::move(edited);
}

std::string settingsHelp() {
  return "keys: pipeline, specular_model, size, material.F, objects[i].material.F (F: ambient, diffuse, "
         "specular, emission, shininess), lights.F, lights[i].F (F: ambient, diffuse, specular, position, "
         "spot_direction, spot_exponent, spot_cutoff, attenuation), light_model.ambient|local_viewer|two_side, "
         "camera.eye|target|up|fovy";
}

Vec3 cameraPivot(const Camera& camera) {
  const Vec3 forward = camera.target - camera.eye;
  const float length = glm::length(forward);
  if (camera.projection == Camera::Projection::Perspective || length == 0) return camera.target;
  return camera.eye + forward / length * (0.5f * (camera.near + camera.far));
}

void orbitCamera(Camera& camera, float yaw_degrees, float pitch_degrees) {
  const Vec3 pivot = cameraPivot(camera);
  const Vec3 forward = glm::normalize(camera.target - camera.eye);
  const Vec3 up = glm::normalize(camera.up);
  Vec3 right = glm::cross(forward, up);
  if (glm::length(right) < 1e-6f) return;
  right = glm::normalize(right);
  const glm::quat rotation = glm::angleAxis(glm::radians(yaw_degrees), up) *
                             glm::angleAxis(glm::radians(pitch_degrees), right);
  camera.eye = pivot + rotation * (camera.eye - pivot);
  camera.target = pivot + rotation * (camera.target - pivot);
  // Keep up exactly perpendicular to the view direction, so it never becomes parallel.
  const Vec3 new_forward = glm::normalize(camera.target - camera.eye);
  const Vec3 new_right = glm::normalize(rotation * right);
  camera.up = glm::normalize(glm::cross(new_right, new_forward));
}

void panCamera(Camera& camera, float dx_pixels, float dy_pixels, int width, int height) {
  const Vec3 forward = camera.target - camera.eye;
  const float distance = glm::length(forward);
  if (distance == 0 || width <= 0 || height <= 0) return;
  const Vec3 f = forward / distance;
  const Vec3 right = glm::normalize(glm::cross(f, camera.up));
  const Vec3 up = glm::cross(right, f);
  float per_x, per_y;  // world units per pixel at the pivot
  if (camera.projection == Camera::Projection::Perspective) {
    per_y = 2 * distance * std::tan(glm::radians(camera.fovy) / 2) / float(height);
    per_x = per_y;
  } else {
    per_x = (camera.right - camera.left) / float(width);
    per_y = (camera.top - camera.bottom) / float(height);
  }
  const Vec3 move = -dx_pixels * per_x * right + dy_pixels * per_y * up;
  camera.eye += move;
  camera.target += move;
}

void zoomCamera(Camera& camera, float factor) {
  if (!(factor > 0)) return;
  if (camera.projection == Camera::Projection::Perspective) {
    const Vec3 offset = camera.eye - camera.target;
    const float distance = glm::length(offset) * factor;
    if (distance < 1e-3f || distance > 1e4f) return;
    camera.eye = camera.target + offset * factor;
  } else {
    const float cx = 0.5f * (camera.left + camera.right), cy = 0.5f * (camera.bottom + camera.top);
    const float half_w = 0.5f * (camera.right - camera.left) * factor;
    const float half_h = 0.5f * (camera.top - camera.bottom) * factor;
    if (std::abs(half_w) < 1e-4f || std::abs(half_h) < 1e-4f) return;
    camera.left = cx - half_w;
    camera.right = cx + half_w;
    camera.bottom = cy - half_h;
    camera.top = cy + half_h;
  }
}

bool sameCamera(const Camera& a, const Camera& b) {
  return a.projection == b.projection && a.left == b.left && a.right == b.right && a.bottom == b.bottom &&
         a.top == b.top && a.fovy == b.fovy && a.aspect == b.aspect && a.near == b.near && a.far == b.far &&
         a.eye == b.eye && a.target == b.target && a.up == b.up;
}

}  // namespace shadelab::viewer

#include "scene_edit.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace shadelab::viewer {

namespace {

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

class Value {
 public:
  Value(std::string key, std::string text) : key_(std::move(key)), text_(std::move(text)) {}

  std::vector<float> numbers(std::initializer_list<std::size_t> counts, const char* shape) const {
    std::vector<float> out;
    for (const std::string& part : split(text_, ',')) {
      const std::string t = trim(part);
      char* end = nullptr;
      errno = 0;
      const float v = std::strtof(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v))
        fail(std::string("must be ") + shape + " (numbers separated by commas)");
      out.push_back(v);
    }
    if (std::find(counts.begin(), counts.end(), out.size()) == counts.end())
      fail(std::string("must be ") + shape + "; got " + std::to_string(out.size()) + " numbers");
    return out;
  }
  float number(float lo, float hi, const char* range) const {
    const float v = numbers({1}, "one number")[0];
    if (!(v >= lo && v <= hi)) fail(std::string("must be in ") + range);
    return v;
  }
  Color4 color() const {
    const auto v = numbers({3, 4}, "a color r,g,b or r,g,b,a");
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }
  Vec3 vec3() const {
    const auto v = numbers({3}, "x,y,z");
    return {v[0], v[1], v[2]};
  }
  bool boolean() const {
    if (text_ == "true" || text_ == "1") return true;
    if (text_ == "false" || text_ == "0") return false;
    fail("must be true or false");
  }
  const std::string& text() const { return text_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw SettingError("--set " + key_ + "=" + text_ + ": " + key_ + " " + what);
  }

 private:
  std::string key_, text_;
};

void setMaterial(Material& m, const std::string& field, const Value& v) {
  if (field == "ambient") m.ambient = v.color();
  else if (field == "diffuse") m.diffuse = v.color();
  else if (field == "specular") m.specular = v.color();
  else if (field == "emission") m.emission = v.color();
  else if (field == "shininess") m.shininess = v.number(0, 128, "[0, 128]");
  else v.fail("is not a material field; use ambient, diffuse, specular, emission or shininess");
}

void setLight(Light& l, const std::string& field, const Value& v) {
  if (field == "ambient") l.ambient = v.color();
  else if (field == "diffuse") l.diffuse = v.color();
  else if (field == "specular") l.specular = v.color();
  else if (field == "position") {
    const auto p = v.numbers({4}, "x,y,z,w (w = 0: directional)");
    l.position = {p[0], p[1], p[2], p[3]};
  } else if (field == "spot_direction") l.spot_direction = v.vec3();
  else if (field == "spot_exponent") l.spot_exponent = v.number(0, 128, "[0, 128]");
  else if (field == "spot_cutoff") {
    const float c = v.numbers({1}, "one number")[0];
    if (!((c >= 0 && c <= 90) || c == 180)) v.fail("must be in [0, 90], or 180 for no spotlight");
    l.spot_cutoff = c;
  } else if (field == "attenuation") {
    const auto k = v.numbers({3}, "k0,k1,k2");
    if (k[0] < 0 || k[1] < 0 || k[2] < 0) v.fail("must be >= 0 (constant, linear, quadratic)");
    l.constant_attenuation = k[0];
    l.linear_attenuation = k[1];
    l.quadratic_attenuation = k[2];
  } else {
    v.fail("is not a light field; use ambient, diffuse, specular, position, spot_direction, "
           "spot_exponent, spot_cutoff or attenuation");
  }
  if (l.position.w == 0 && l.spot_cutoff != 180)
    v.fail("would make a directional light (w = 0) a spotlight; GL spotlights need w != 0");
}

template <class T, class F>
void forSelected(std::vector<T>& items, const Segment& segment, const Value& v, const char* what, F&& apply) {
  if (segment.index) {
    if (*segment.index >= items.size())
      v.fail(std::string("names ") + what + " " + std::to_string(*segment.index) + ", but the scene has " +
             std::to_string(items.size()));
    apply(items[*segment.index]);
  } else {
    if (items.empty()) v.fail(std::string("applies to every ") + what + ", but the scene has none");
    for (T& item : items) apply(item);
  }
}

}  // namespace

void applyTo(Scene& scene, const std::string& assignment);

const char* toString(Pipeline pipeline) {
  switch (pipeline) {
    case Pipeline::Gl: return "gl";
    case Pipeline::Gouraud: return "gouraud";
    case Pipeline::Phong: return "phong";
  }
  return "?";
}

std::vector<Pipeline> allowedPipelines(const Scene& scene) {
  const bool textured = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.texture.has_value(); });
  const bool sphere = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.sphere_mapping; });
  std::vector<Pipeline> out;
  if (!sphere) out.push_back(Pipeline::Gl);
  if (!sphere && !textured && scene.lighting) out.push_back(Pipeline::Gouraud);
  out.push_back(Pipeline::Phong);
  return out;
}

void applySetting(Scene& target, const std::string& assignment) {
  Scene scene = target;  // a refused setting changes nothing
  applyTo(scene, assignment);
  target = std::move(scene);
}

void applyTo(Scene& scene, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw SettingError("--set " + assignment + ": write key=value, e.g. material.shininess=20");
  const std::string key = trim(assignment.substr(0, equals));
  const Value v(key, trim(assignment.substr(equals + 1)));
  std::vector<Segment> path;
  for (const std::string& part : split(key, '.')) path.push_back(parseSegment(part, key));

  const auto field = [&](std::size_t n) -> const std::string& {
    if (path.size() != n + 1) v.fail("is not a known key; " + settingsHelp());
    return path[n].name;
  };
  const std::string& head = path[0].name;
  if (head == "pipeline" && path.size() == 1) {
    Pipeline p;
    if (v.text() == "gl") p = Pipeline::Gl;
    else if (v.text() == "gouraud") p = Pipeline::Gouraud;
    else if (v.text() == "phong") p = Pipeline::Phong;
    else v.fail("must be gl, gouraud or phong");
    const auto allowed = allowedPipelines(scene);
    if (std::find(allowed.begin(), allowed.end(), p) == allowed.end())
      v.fail("cannot be " + v.text() + " for this scene (gouraud needs lights and no texture; sphere-mapped "
             "texture coordinates need phong)");
    scene.pipeline = p;
  } else if (head == "specular_model" && path.size() == 1) {
    if (v.text() == "blinn") scene.specular_model = ex02::SpecularModel::Blinn;
    else if (v.text() == "phong") scene.specular_model = ex02::SpecularModel::Phong;
    else v.fail("must be blinn or phong");
  } else if (head == "size" && path.size() == 1) {
    const auto s = v.numbers({2}, "W,H");
    if (s[0] < 1 || s[1] < 1 || s[0] > 4096 || s[1] > 4096 || s[0] != std::floor(s[0]) || s[1] != std::floor(s[1]))
      v.fail("must be two integers in [1, 4096]");
    scene.width = int(s[0]);
    scene.height = int(s[1]);
    scene.camera.aspect = float(scene.width) / float(scene.height);
  } else if (head == "material" && !path[0].index) {
    const std::string& f = field(1);
    Segment all{"objects", std::nullopt};
    forSelected(scene.objects, all, v, "object", [&](Object& o) { setMaterial(o.material, f, v); });
  } else if (head == "objects" && path.size() == 3 && path[1].name == "material") {
    const std::string& f = field(2);
    forSelected(scene.objects, path[0], v, "object", [&](Object& o) { setMaterial(o.material, f, v); });
  } else if (head == "lights" || (head == "light" && !path[0].index)) {
    const std::string& f = field(1);
    forSelected(scene.lights, path[0], v, "light", [&](Light& l) { setLight(l, f, v); });
  } else if (head == "light_model") {
    const std::string& f = field(1);
    if (f == "ambient") scene.light_model.ambient = v.color();
    else if (f == "local_viewer") scene.light_model.local_viewer = v.boolean();
    else if (f == "two_side") scene.light_model.two_side = v.boolean();
    else v.fail("is not a light_model field; use ambient, local_viewer or two_side");
  } else if (head == "camera") {
    const std::string& f = field(1);
    Camera c = scene.camera;
    if (f == "eye") c.eye = v.vec3();
    else if (f == "target") c.target = v.vec3();
    else if (f == "up") c.up = v.vec3();
    else if (f == "fovy") {
      if (c.projection != Camera::Projection::Perspective) v.fail("applies only to a perspective camera");
      c.fovy = v.number(1, 179, "[1, 179] degrees");
    } else {
      v.fail("is not an editable camera field; use eye, target, up or fovy");
    }
    const Vec3 forward = c.target - c.eye;
    if (glm::length(forward) == 0 || glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f)
      v.fail("leaves the camera without a view direction (eye = target, or up parallel to it)");
    scene.camera = c;
  } else {
    v.fail("is not a known key; " + settingsHelp());
  }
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

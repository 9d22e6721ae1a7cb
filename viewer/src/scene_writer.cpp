#include "scene_writer.h"

#include "scene_edit.h"
#include "shadelab/atomic_file.h"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shadelab::viewer {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The float's shortest decimal form as a double, so 0.2f is written 0.2 and
// reads back as the same float.
Json number(float value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  *end = '\0';
  return std::strtod(buffer, nullptr);
}

Json color(const Color4& c) {
  Json out = {number(c.r), number(c.g), number(c.b)};
  if (c.a != 1) out.push_back(number(c.a));
  return out;
}

Json vec3(const Vec3& v) { return {number(v.x), number(v.y), number(v.z)}; }

Json material(const Material& m) {
  return {{"ambient", color(m.ambient)},   {"diffuse", color(m.diffuse)},
          {"specular", color(m.specular)}, {"emission", color(m.emission)},
          {"shininess", number(m.shininess)}};
}

void writeLight(Json& out, const Light& l) {
  const bool at_infinity = l.position.w == 0;
  const bool spot = l.spot_cutoff != 180;
  if (out.contains("kind")) {
    if (at_infinity && !spot) out["kind"] = "directional";
    else if (!at_infinity && !spot) out["kind"] = "point";
    else if (!at_infinity && spot) out["kind"] = "spot";
    else out.erase("kind");
  }
  out["position"] = {number(l.position.x), number(l.position.y), number(l.position.z), number(l.position.w)};
  out["ambient"] = color(l.ambient);
  out["diffuse"] = color(l.diffuse);
  out["specular"] = color(l.specular);
  out["spot_direction"] = vec3(l.spot_direction);
  out["spot_exponent"] = number(l.spot_exponent);
  out["spot_cutoff"] = number(l.spot_cutoff);
  out["attenuation"] = {number(l.constant_attenuation), number(l.linear_attenuation),
                        number(l.quadratic_attenuation)};
}

Json camera(const Camera& c) {
  Json out;
  const bool perspective = c.projection == Camera::Projection::Perspective;
  out["projection"] = perspective ? "perspective" : "orthographic";
  if (perspective) {
    out["fovy"] = number(c.fovy);
  } else {
    out["left"] = number(c.left);
    out["right"] = number(c.right);
    out["bottom"] = number(c.bottom);
    out["top"] = number(c.top);
  }
  out["near"] = number(c.near);
  out["far"] = number(c.far);
  out["eye"] = vec3(c.eye);
  out["target"] = vec3(c.target);
  out["up"] = vec3(c.up);
  return out;
}

bool sameFolder(const fs::path& a, const fs::path& b) {
  std::error_code error;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), error);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b), error);
  return ca == cb;
}

// A relative "file" becomes absolute (relative paths start at the scene's folder).
void absolutize(Json& node, const fs::path& folder) {
  if (!node.is_object() || !node.contains("file") || !node["file"].is_string()) return;
  const fs::path given = node["file"].get<std::string>();
  if (given.empty() || given.is_absolute()) return;
  node["file"] = fs::absolute(folder / given).lexically_normal().string();
}

}  // namespace

Json sceneJson(const Scene& edited, const fs::path& output_file) {
  Json doc;
  {
    std::ifstream in(edited.file, std::ios::binary);
    if (!in) throw std::runtime_error(edited.file.string() + ": cannot read the scene file to save its edits");
    std::ostringstream text;
    text << in.rdbuf();
    doc = Json::parse(text.str());  // loadScene read it before, so it parses
  }
  if (!doc.is_object()) throw std::runtime_error(edited.file.string() + ": not a scene file");

  if (doc.contains("size") || edited.width != 256 || edited.height != 256)
    doc["size"] = {edited.width, edited.height};
  doc["pipeline"] = toString(edited.pipeline);
  if (doc.contains("specular_model") || edited.specular_model != ex02::SpecularModel::Blinn)
    doc["specular_model"] = edited.specular_model == ex02::SpecularModel::Blinn ? "blinn" : "phong";
  Camera defaults;
  defaults.aspect = edited.camera.aspect;
  if (doc.contains("camera") || !sameCamera(edited.camera, defaults)) doc["camera"] = camera(edited.camera);

  if (doc.contains("objects") && doc["objects"].is_array()) {
    Json& objects = doc["objects"];
    for (std::size_t i = 0; i < objects.size() && i < edited.objects.size(); ++i) {
      const bool lit_before = objects[i].contains("material");
      if (lit_before || edited.lighting) objects[i]["material"] = material(edited.objects[i].material);
    }
  }
  if (!edited.lights.empty()) {
    if (!doc.contains("lights") || !doc["lights"].is_array()) doc["lights"] = Json::array();
    Json& lights = doc["lights"];
    while (lights.size() < edited.lights.size()) lights.push_back(Json::object());
    for (std::size_t i = 0; i < edited.lights.size(); ++i) writeLight(lights[i], edited.lights[i]);
  }
  if (doc.contains("lighting") || edited.lighting != !edited.lights.empty()) doc["lighting"] = edited.lighting;
  if (doc.contains("light_model") || edited.light_model.local_viewer || edited.light_model.two_side ||
      edited.light_model.ambient != LightModel{}.ambient) {
    doc["light_model"] = {{"ambient", color(edited.light_model.ambient)},
                          {"local_viewer", edited.light_model.local_viewer},
                          {"two_side", edited.light_model.two_side}};
  }

  const fs::path from = edited.file.parent_path();
  if (!sameFolder(from, output_file.parent_path().empty() ? fs::path(".") : output_file.parent_path())) {
    if (doc.contains("objects") && doc["objects"].is_array())
      for (Json& o : doc["objects"]) {
        if (!o.is_object()) continue;
        if (o.contains("mesh")) absolutize(o["mesh"], from);
        if (o.contains("texture") && o["texture"].is_object() && o["texture"].contains("image"))
          absolutize(o["texture"]["image"], from);
      }
    if (doc.contains("background_cube_map") && doc["background_cube_map"].is_array())
      for (Json& face : doc["background_cube_map"]) absolutize(face, from);
  }
  return doc;
}

void saveScene(const Scene& edited, const fs::path& output_file) {
  const Json doc = sceneJson(edited, output_file);
  try {
    if (output_file.has_parent_path()) fs::create_directories(output_file.parent_path());
    writeFileAtomically(output_file, doc.dump(2) + "\n");
  } catch (const std::exception& e) {
    throw std::runtime_error(output_file.string() + ": cannot write the scene: " + e.what());
  }
}

}  // namespace shadelab::viewer

// Framework internals: students need not read this.
// The scene schema, written: the mirror of scene_reader.h, field by field.
#include "shadelab/scene_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "shadelab/atomic_file.h"
#include "shadelab/scene_names.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
namespace names = scene_names;

namespace {

// The float's shortest decimal form as a double, so 0.2f is written 0.2 and
// reads back as the same float.
Json number(float value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer - 1, value).ptr;
  *end = '\0';
  return std::strtod(buffer, nullptr);
}

Json color(const Color4& c) {
  Json out = {number(c.r), number(c.g), number(c.b)};
  if (c.a != 1) out.push_back(number(c.a));
  return out;
}

Json vec3(const Vec3& v) { return {number(v.x), number(v.y), number(v.z)}; }
Json vec2(const Vec2& v) { return {number(v.x), number(v.y)}; }

template <class E, std::size_t N>
std::string name(const EnumName<E> (&table)[N], const E& value) {
  return std::string(names::nameOf(table, value));
}

// Writes `value` under `key` when it differs from `fallback`.
template <class T, class Write>
void unlessDefault(Json& out, const char* key, const T& value, const T& fallback, Write write) {
  if (!(value == fallback)) out[key] = write(value);
}

// Where file references point from the new file.
struct Paths {
  fs::path scene_folder;  // of the scene's own file
  bool moved = false;     // written to another folder

  std::string texture(const std::string& given) const {
    if (!moved || given.empty() || fs::path(given).is_absolute()) return given;
    return fs::absolute(scene_folder / given).lexically_normal().string();
  }
  std::string obj(const std::string& given) const {
    if (moved)
      throw std::runtime_error("the OBJ mesh " + given + " must stay inside the scene's folder; save the scene in " +
                               (scene_folder.empty() ? fs::path(".") : scene_folder).string());
    return given;
  }
};

bool sameFolder(const fs::path& a, const fs::path& b) {
  std::error_code error;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a.empty() ? fs::path(".") : a), error);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b.empty() ? fs::path(".") : b), error);
  return ca == cb;
}

Json camera(const Camera& c) {
  Camera fallback;
  Json out = Json::object();
  const bool perspective = c.projection == Camera::Projection::Perspective;
  if (perspective) {
    out["projection"] = name(names::kProjections, c.projection);
    fallback.near = 0.1f;
    fallback.far = 100;
    unlessDefault(out, "fovy", c.fovy, fallback.fovy, number);
  } else {
    unlessDefault(out, "left", c.left, fallback.left, number);
    unlessDefault(out, "right", c.right, fallback.right, number);
    unlessDefault(out, "bottom", c.bottom, fallback.bottom, number);
    unlessDefault(out, "top", c.top, fallback.top, number);
  }
  unlessDefault(out, "near", c.near, fallback.near, number);
  unlessDefault(out, "far", c.far, fallback.far, number);
  unlessDefault(out, "eye", c.eye, fallback.eye, vec3);
  unlessDefault(out, "target", c.target, fallback.target, vec3);
  unlessDefault(out, "up", c.up, fallback.up, vec3);
  return out;
}

Json mesh(const MeshSpec& m, const Paths& paths) {
  using Kind = MeshSpec::Kind;
  Json out = {{"kind", name(names::kMeshKinds, m.kind)}};
  switch (m.kind) {
    case Kind::Parallelogram:
    case Kind::Triangle:
    case Kind::Quad:
    case Kind::Cube: break;
    case Kind::Polygon: out["sides"] = m.sides; break;
    case Kind::Sphere:
      out["stacks"] = m.stacks;
      out["slices"] = m.slices;
      break;
    case Kind::Plane:
      out["nx"] = m.nx;
      out["ny"] = m.ny;
      break;
    case Kind::Torus:
      out["major_radius"] = number(m.major_radius);
      out["minor_radius"] = number(m.minor_radius);
      out["rings"] = m.rings;
      out["sides"] = m.sides;
      break;
    case Kind::Obj: out["file"] = paths.obj(m.file); break;
    case Kind::Vertices: {
      Json& list = out["positions"] = Json::array();
      for (const Vec3& p : m.positions) list.push_back(vec3(p));
      break;
    }
  }
  return out;
}

// "points", "lines" and "polygon_mode", where the object has them.
void pointsAndLines(const Object& o, Json& out) {
  if (o.point_size) out["points"] = {{"size", number(*o.point_size)}};
  if (o.lines) {
    Json& lines = out["lines"] = {{"kind", name(names::kLineKinds, o.lines->kind)}, {"width", number(o.lines->width)}};
    if (o.lines->stippled) {
      char pattern[8];
      std::snprintf(pattern, sizeof pattern, "0x%04X", unsigned(o.lines->stipple.pattern));
      lines["stipple"] = {{"factor", o.lines->stipple.factor}, {"pattern", pattern}};
    }
  }
  if (o.polygon_mode != ex01::PolygonMode::Fill)
    out["polygon_mode"] = {{"mode", name(names::kPolygonModes, o.polygon_mode)},
                           {o.polygon_mode == ex01::PolygonMode::Point ? "size" : "width",
                            number(o.polygon_mode_size)}};
}

Json transform(const Transform& t) {
  const Transform fallback;
  Json out = Json::object();
  unlessDefault(out, "translate", t.translate, fallback.translate, vec3);
  if (t.rotate_degrees != fallback.rotate_degrees || t.rotate_axis != fallback.rotate_axis)
    out["rotate"] = {number(t.rotate_degrees), number(t.rotate_axis.x), number(t.rotate_axis.y),
                     number(t.rotate_axis.z)};
  if (t.scale != fallback.scale)
    out["scale"] = t.scale.x == t.scale.y && t.scale.y == t.scale.z ? number(t.scale.x) : vec3(t.scale);
  return out;
}

Json material(const Material& m) {
  const Material fallback;
  Json out = Json::object();
  unlessDefault(out, "ambient", m.ambient, fallback.ambient, color);
  unlessDefault(out, "diffuse", m.diffuse, fallback.diffuse, color);
  unlessDefault(out, "specular", m.specular, fallback.specular, color);
  unlessDefault(out, "emission", m.emission, fallback.emission, color);
  unlessDefault(out, "shininess", m.shininess, fallback.shininess, number);
  return out;
}

Json image(const TextureImageSpec& i, const Paths& paths) {
  using Source = TextureImageSpec::Source;
  if (i.source == Source::File) return {{"file", paths.texture(i.file)}};
  const TextureImageSpec fallback;
  Json out = {{"generator", name(names::kImageGenerators, i.source)}, {"size", {i.width, i.height}}};
  if (i.source == Source::Checkerboard) out["squares"] = i.squares;
  if (i.source == Source::UvGrid) out["cells"] = i.cells;
  if (i.first != fallback.first || i.second != fallback.second) out["colors"] = {color(i.first), color(i.second)};
  return out;
}

Json texture(const TextureSpec& t, const Paths& paths) {
  const TextureSpec fallback;
  const SamplerState& s = t.sampler;
  Json out = {{"image", image(t.source, paths)}};
  unlessDefault(out, "rescale_to_power_of_two", t.rescale_to_power_of_two, fallback.rescale_to_power_of_two,
                [](bool b) { return Json(b); });
  unlessDefault(out, "mipmaps", t.mipmaps, fallback.mipmaps, [](bool b) { return Json(b); });
  unlessDefault(out, "mag", s.mag, fallback.sampler.mag, [](Filter f) { return name(names::kMagFilters, f); });
  const auto min = std::pair(s.min, s.mip);
  unlessDefault(out, "min", min, std::pair(fallback.sampler.min, fallback.sampler.mip),
                [](const std::pair<Filter, MipFilter>& m) { return name(names::kMinFilters, m); });
  if (s.wrap_s != fallback.sampler.wrap_s || s.wrap_t != fallback.sampler.wrap_t) {
    out["wrap"] = s.wrap_s == s.wrap_t ? Json(name(names::kWrapModes, s.wrap_s))
                                       : Json{name(names::kWrapModes, s.wrap_s), name(names::kWrapModes, s.wrap_t)};
  }
  unlessDefault(out, "border", s.border, fallback.sampler.border, color);
  unlessDefault(out, "env", t.env, fallback.env, [](EnvMode e) { return name(names::kEnvModes, e); });
  if (t.upload)
    out["upload"] = {{"format", name(names::kPixelFormats, t.upload->components)}, {"alignment", t.upload->alignment}};
  return out;
}

Json object(const Object& o, const Paths& paths) {
  const Object fallback;
  Json out = {{"mesh", mesh(o.mesh_spec, paths)}};
  if (Json t = transform(o.transform); !t.empty()) out["transform"] = std::move(t);
  // A look's material is the student's lookMaterial, never the scene's.
  if (Json m = material(o.material); !m.empty() && !o.look) out["material"] = std::move(m);
  unlessDefault(out, "color", o.color, fallback.color, color);
  if (o.vertex_colors == VertexColors::Floats) {
    Json& list = out["colors"] = Json::array();
    for (const Color4& c : o.mesh.colors) list.push_back(color(c));
  } else if (o.vertex_colors == VertexColors::Bytes) {
    Json& list = out["colors_ub"] = Json::array();
    for (const Color4& c : o.mesh.colors)
      list.push_back({std::lround(c.r * 255.0f), std::lround(c.g * 255.0f), std::lround(c.b * 255.0f)});
  }
  unlessDefault(out, "draw", o.draw, fallback.draw, [](GlDraw d) { return name(names::kDraws, d); });
  unlessDefault(out, "normals", o.normals, fallback.normals, [](NormalSource n) { return name(names::kNormals, n); });
  if (o.color_material) out["color_material"] = name(names::kColorMaterialModes, *o.color_material);
  if (o.look) out["look"] = name(names::kMaterialLooks, *o.look);
  if (o.texture) out["texture"] = texture(*o.texture, paths);
  if (o.texcoords_from != TexcoordSource::Mesh) {
    out["texcoords"] = name(names::kTexcoordSources, o.texcoords_from);
  } else if (o.texcoord_scale != fallback.texcoord_scale || o.texcoord_offset != fallback.texcoord_offset) {
    out["texcoords"] = {{"scale", vec2(o.texcoord_scale)}, {"offset", vec2(o.texcoord_offset)}};
  }
  pointsAndLines(o, out);
  return out;
}

Json light(const Light& l, std::size_t index) {
  const Light fallback = defaultLight(index);
  Json out = Json::object();
  // GL has no kinds; written where the values make one, so a reader sees the intent.
  const bool at_infinity = l.position.w == 0, spot = l.spot_cutoff != 180;
  if (!(at_infinity && spot)) {
    const LightKind kind = at_infinity ? LightKind::Directional : spot ? LightKind::Spot : LightKind::Point;
    out["kind"] = name(names::kLightKinds, kind);
  }
  out["position"] = {number(l.position.x), number(l.position.y), number(l.position.z), number(l.position.w)};
  unlessDefault(out, "ambient", l.ambient, fallback.ambient, color);
  unlessDefault(out, "diffuse", l.diffuse, fallback.diffuse, color);
  unlessDefault(out, "specular", l.specular, fallback.specular, color);
  unlessDefault(out, "spot_direction", l.spot_direction, fallback.spot_direction, vec3);
  unlessDefault(out, "spot_exponent", l.spot_exponent, fallback.spot_exponent, number);
  unlessDefault(out, "spot_cutoff", l.spot_cutoff, fallback.spot_cutoff, number);
  if (l.constant_attenuation != fallback.constant_attenuation || l.linear_attenuation != fallback.linear_attenuation ||
      l.quadratic_attenuation != fallback.quadratic_attenuation) {
    out["attenuation"] = {number(l.constant_attenuation), number(l.linear_attenuation),
                          number(l.quadratic_attenuation)};
  }
  return out;
}

Json lightModel(const LightModel& m) {
  const LightModel fallback;
  Json out = Json::object();
  unlessDefault(out, "ambient", m.ambient, fallback.ambient, color);
  unlessDefault(out, "local_viewer", m.local_viewer, fallback.local_viewer, [](bool b) { return Json(b); });
  unlessDefault(out, "two_side", m.two_side, fallback.two_side, [](bool b) { return Json(b); });
  return out;
}

// Every field, default or not: a fog block is short and reads better whole.
Json fog(const ex04::Fog& f) {
  return {{"mode", name(names::kFogModes, f.mode)}, {"density", f.density}, {"start", f.start}, {"end", f.end},
          {"color", color(f.color)}};
}

}  // namespace

Json sceneJson(const Scene& scene, const fs::path& output_file) {
  const Scene fallback;
  const Paths paths{scene.file.parent_path(), !sameFolder(scene.file.parent_path(), output_file.parent_path())};
  Json out = Json::object();
  if (!scene.title.empty()) out["title"] = scene.title;
  if (!scene.description.empty()) out["description"] = scene.description;
  if (scene.width != fallback.width || scene.height != fallback.height) out["size"] = {scene.width, scene.height};
  out["pipeline"] = name(names::kPipelines, scene.pipeline);
  unlessDefault(out, "shade_model", scene.shade_model, fallback.shade_model,
                [](ex01::ShadeModel m) { return name(names::kShadeModels, m); });
  unlessDefault(out, "specular_model", scene.specular_model, fallback.specular_model,
                [](ex02::SpecularModel m) { return name(names::kSpecularModels, m); });
  unlessDefault(out, "background", scene.background, fallback.background, color);
  if (scene.background_cube_map) {
    Json& faces = out["background_cube_map"] = Json::array();
    for (const TextureImageSpec& face : scene.background_cube_map_images) faces.push_back(image(face, paths));
  }
  if (Json c = camera(scene.camera); !c.empty()) out["camera"] = std::move(c);
  if (!scene.objects.empty()) {
    Json& objects = out["objects"] = Json::array();
    for (const Object& o : scene.objects) objects.push_back(object(o, paths));
  }
  if (scene.lighting != !scene.lights.empty()) out["lighting"] = scene.lighting;
  if (!scene.lights.empty()) {
    Json& lights = out["lights"] = Json::array();
    for (std::size_t i = 0; i < scene.lights.size(); ++i) lights.push_back(light(scene.lights[i], i));
  }
  if (Json m = lightModel(scene.light_model); !m.empty()) out["light_model"] = std::move(m);
  if (scene.fog) out["fog"] = fog(*scene.fog);
  if (scene.grading) out["grading"] = Json::parse(scene.grading->value().dump());
  return out;
}

std::string sceneText(const Scene& scene, const fs::path& output_file) {
  return sceneJson(scene, output_file).dump(2) + "\n";
}

void saveScene(const Scene& scene, const fs::path& output_file) {
  const std::string text = sceneText(scene, output_file);
  try {
    if (output_file.has_parent_path()) fs::create_directories(output_file.parent_path());
    writeFileAtomically(output_file, text);
  } catch (const std::exception& e) {
    throw std::runtime_error(output_file.string() + ": cannot write the scene: " + e.what());
  }
}

}  // namespace shadelab

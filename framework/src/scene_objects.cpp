// Framework internals: students need not read this.
// The scene schema's objects: meshes (generated or OBJ), transforms, per-vertex
// colors and texture-coordinate transforms.
#include <algorithm>
#include <cstdint>
#include <system_error>

#include "scene_reader.h"
#include "shadelab/meshes.h"
#include "shadelab/scene_names.h"

namespace shadelab {

bool usesColorMaterial(const Scene& scene) {
  return scene.lighting && std::any_of(scene.objects.begin(), scene.objects.end(),
                                       [](const Object& o) { return o.color_material.has_value(); });
}

bool usesLooks(const Scene& scene) {
  return std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.look.has_value(); });
}

}  // namespace shadelab

namespace shadelab::detail {

namespace fs = std::filesystem;

Object SceneReader::parseObject(const JsonNode& node) const {
  expectObject(node, "{\"mesh\": {\"kind\": \"cube\"}, \"color\": [1, 0, 0]}");
  checkKeys(node, {"mesh", "transform", "material", "color", "colors", "colors_ub", "draw", "normals", "texture",
                   "texcoords", "color_material", "look", "points", "lines", "polygon_mode"});
  Object object;
  if (auto n = member(node, "texture")) object.texture = parseTexture(*n);
  if (auto n = member(node, "normals")) object.normals = choice(*n, scene_names::kNormals);
  if (auto n = member(node, "draw")) object.draw = choice(*n, scene_names::kDraws);
  if (auto n = member(node, "color")) object.color = color(*n);
  if (auto n = member(node, "color_material")) object.color_material = choice(*n, scene_names::kColorMaterialModes);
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
  if (auto n = member(node, "look")) {
    object.look = choice(*n, scene_names::kMaterialLooks);
    if (auto material = member(node, "material"))
      fail(*material, name(node) + " has a \"look\", whose material is the student's lookMaterial (EX2.18); "
                                   "remove its \"material\"");
  }
  parseVertexColors(node, object);
  if (object.draw == GlDraw::Framework && object.vertex_colors != VertexColors::Uniform)
    fail(firstOf(node, {"colors", "colors_ub"}),
         name(node) + " has \"draw\": \"framework\", which draws the object in its one \"color\"; "
                      "remove its per-vertex colors or draw it with \"colored_mesh_3f\"");
  if (auto n = member(node, "texcoords")) parseTexcoords(*n, object);
  if (object.texture && object.mesh.texcoords.empty() && object.texcoords_from == TexcoordSource::Mesh)
    fail(*member(node, "texture"), name(node) + " has a texture but its mesh (" + object.mesh_description +
                                       ") has no texture coordinates");
  if (texGen(object) != TexGenMode::None) checkObjectTexGen(node, object);
  parsePointsAndLines(node, object);
  return object;
}

// A scene with looks (the materials practical) is lit by the framework's own
// GL calls with the student's coefficients, so it may hold nothing that another
// student function would draw: lit, "gl", mesh normals, untextured, no colour
// material (docs/scenes.md, "Looks").
void SceneReader::checkLooks(const JsonNode& root, const Scene& scene) const {
  if (!usesLooks(scene)) return;
  const JsonNode objects = *member(root, "objects");
  std::size_t first = 0;
  while (!scene.objects[first].look) ++first;
  const JsonNode look = *member(element(objects, first), "look");
  if (!scene.lighting) failAtKey(look, look.path + " is a lit material; give the scene \"lights\"");
  if (scene.pipeline != Pipeline::Gl)
    failAtKey(look, look.path + " is graded on the coefficients alone, lit by OpenGL itself through the "
                                "framework's calls; give the scene \"pipeline\": \"gl\"");
  for (const char* key : {"fog", "background_cube_map"})  // drawn by exercise 04's and 03's functions
    if (auto n = member(root, key))
      failAtKey(*n, std::string("a scene with a \"look\" grades EX2.18 alone; remove its \"") + key + "\"");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const JsonNode object = element(objects, i);
    const char* why = o.texture                    ? "texture"
                      : o.color_material           ? "color_material"
                      : o.normals != NormalSource::Mesh ? "normals"
                                                   : nullptr;
    if (why)
      fail(*member(object, why), name(object) + " is in a scene with a \"look\", which the framework draws with "
                                 "its own calls; remove its \"" + why + "\" (mesh normals only, untextured)");
    if (o.mesh.normals.empty())
      fail(object, name(object) + "'s mesh (" + o.mesh_description + ") has no normals to light it with");
  }
}

// What GL's texture coordinate generation needs from the object itself (the
// scene's part is in SceneReader::checkTexGen, scene_reader.cpp).
void SceneReader::checkObjectTexGen(const JsonNode& node, const Object& object) const {
  const JsonNode texcoords = *member(node, "texcoords");
  if (object.mesh.normals.empty())
    fail(texcoords, name(node) + "'s mesh (" + object.mesh_description +
                        ") has no normals, and GL generates sphere and reflection maps from the normal");
  if (texGen(object) == TexGenMode::SphereMap && !object.texture)
    fail(texcoords, "\"sphere_map\" samples the object's \"texture\" (the picture of a mirror ball); "
                    "add one, e.g. \"texture\": {\"image\": {\"generator\": \"uv_grid\"}}");
  if (texGen(object) == TexGenMode::ReflectionMap && object.texture)
    fail(*member(node, "texture"), "\"reflection_map\" mirrors the scene's \"background_cube_map\"; "
                                   "remove the object's \"texture\"");
  if (object.texture && object.texture->upload)
    fail(*member(*member(node, "texture"), "upload"),
         "a texture with generated coordinates is made by the framework; remove \"upload\"");
}

// "texcoords": "lat_long" (per pixel, the student's latLongMapping),
// "sphere_map" or "reflection_map" (generated per vertex: glTexGen), or
// {"scale": [sx, st], "offset": [os, ot]}: st' = st * scale + offset, e.g. to
// run coordinates from -1 to 2 and show the wrap modes.
void SceneReader::parseTexcoords(const JsonNode& node, Object& object) const {
  if (node->is_string()) {
    if (string(node) == "sphere")
      fail(node, "\"texcoords\": \"sphere\" is now \"lat_long\" (the latitude-longitude mapping, EX3.9); "
                 "\"sphere_map\" is GL_SPHERE_MAP");
    object.texcoords_from = choice(node, scene_names::kTexcoordSources);
    return;
  }
  expectObject(node, "{\"scale\": [3, 3], \"offset\": [-1, -1]}");
  checkKeys(node, {"scale", "offset"});
  if (auto n = member(node, "scale")) {
    const auto v = floats(*n, {2}, "[sx, st]");
    object.texcoord_scale = {v[0], v[1]};
  }
  if (auto n = member(node, "offset")) {
    const auto v = floats(*n, {2}, "[os, ot]");
    object.texcoord_offset = {v[0], v[1]};
  }
  for (Vec2& st : object.mesh.texcoords) st = st * object.texcoord_scale + object.texcoord_offset;
}

std::string SceneReader::parseMesh(const JsonNode& node, Object& object) const {
  using Kind = MeshSpec::Kind;
  expectObject(node, "{\"kind\": \"sphere\", \"stacks\": 16, \"slices\": 32}");
  const auto kind_node = member(node, "kind");
  if (!kind_node) {
    Keys words;
    for (const auto& row : scene_names::kMeshKinds) words.push_back(row.name);
    fail(node, name(node) + " needs a \"kind\": one of " + quotedList(words));
  }
  MeshSpec& spec = object.mesh_spec;
  spec.kind = choice(*kind_node, scene_names::kMeshKinds);
  const std::string kind_name = kind_node->value->get<std::string>();
  const std::string context = " (a mesh of kind " + inQuotes(kind_name) + ")";

  const auto count = [&](std::string_view key, int& value, int min) {
    if (const auto n = member(node, key)) value = integer(*n, min, kMaxMeshCount);
  };
  const auto required = [&](std::string_view key, const std::string& what) {
    if (!member(node, key)) {
      fail(node, name(node) + " of kind " + inQuotes(kind_name) + " needs " + inQuotes(key) + ": " + what);
    }
  };

  Mesh mesh;
  std::string description = kind_name;
  std::string problem;      // what a throwing generator or loader said
  std::size_t planned = 0;  // the vertices a generator will make, checked before it runs
  const std::string fewer = "use fewer stacks, slices, rings, sides or cells (or fewer objects)";
  try {
    switch (spec.kind) {
      case Kind::Parallelogram:
      case Kind::Triangle:
      case Kind::Quad:
      case Kind::Cube:
        checkKeys(node, {"kind"}, context);
        mesh = spec.kind == Kind::Parallelogram ? meshes::parallelogram()
               : spec.kind == Kind::Triangle    ? meshes::triangle()
               : spec.kind == Kind::Quad        ? meshes::quad()
                                                : meshes::cube();
        break;
      case Kind::Polygon: {
        checkKeys(node, {"kind", "sides"}, context);
        required("sides", "an integer in [3, " + std::to_string(kMaxMeshCount) + "]");
        count("sides", spec.sides, 3);
        description += " " + std::to_string(spec.sides);
        mesh = meshes::polygon(spec.sides);
        break;
      }
      case Kind::Sphere: {
        checkKeys(node, {"kind", "stacks", "slices"}, context);
        count("stacks", spec.stacks, 2);
        count("slices", spec.slices, 3);
        planned = std::size_t(spec.stacks + 1) * std::size_t(spec.slices + 1);
        description += " " + std::to_string(spec.stacks) + "x" + std::to_string(spec.slices);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::uvSphere(spec.stacks, spec.slices);
        break;
      }
      case Kind::Plane: {
        checkKeys(node, {"kind", "nx", "ny"}, context);
        count("nx", spec.nx, 1);
        count("ny", spec.ny, 1);
        planned = std::size_t(spec.nx + 1) * std::size_t(spec.ny + 1);
        description += " " + std::to_string(spec.nx) + "x" + std::to_string(spec.ny);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::plane(spec.nx, spec.ny);
        break;
      }
      case Kind::Torus: {
        checkKeys(node, {"kind", "major_radius", "minor_radius", "rings", "sides"}, context);
        if (auto n = member(node, "minor_radius")) {
          spec.minor_radius = floating(*n);
          if (!(spec.minor_radius > 0)) fail(*n, n->path + " must be > 0; got " + shown(**n));
        }
        if (auto n = member(node, "major_radius")) spec.major_radius = floating(*n);
        if (!(spec.major_radius > spec.minor_radius)) {
          fail(firstOf(node, {"major_radius", "minor_radius"}),
               name(node) + ".major_radius (" + shortNumber(spec.major_radius) +
                   ") must be greater than minor_radius (" + shortNumber(spec.minor_radius) + ")");
        }
        count("rings", spec.rings, 3);
        count("sides", spec.sides, 3);
        planned = std::size_t(spec.rings + 1) * std::size_t(spec.sides + 1);
        description += " R=" + shortNumber(spec.major_radius) + " r=" + shortNumber(spec.minor_radius) + " " +
                       std::to_string(spec.rings) + "x" + std::to_string(spec.sides);
        spend(node, vertices_, planned, kMaxSceneVertices, "vertices", fewer);
        mesh = meshes::torus(spec.major_radius, spec.minor_radius, spec.rings, spec.sides);
        break;
      }
      case Kind::Vertices:
        mesh = parseVertices(node, spec);
        description = "vertices " + std::to_string(mesh.positions.size());
        break;
      case Kind::Obj: {
        checkKeys(node, {"kind", "file"}, context);
        required("file", "the OBJ file's path, relative to the scene file's folder");
        const JsonNode file_node = *member(node, "file");
        spec.file = string(file_node);
        const fs::path path = file().parent_path() / spec.file;
        // Meshes come from the scene's folder (or below it) only; loadObj also
        // checks where symbolic links lead, for the OBJ and its .mtl files.
        const fs::path given(spec.file);
        if (given.is_absolute() || std::find(given.begin(), given.end(), "..") != given.end()) {
          fail(file_node, "the OBJ file " + inQuotes(spec.file) + " must be inside the scene file's folder: " +
                              "give a relative path without '..', e.g. \"models/bunny.obj\"");
        }
        std::error_code error;
        if (spec.file.empty() || !fs::exists(path, error)) {
          fail(file_node, "cannot find the OBJ file " + inQuotes(spec.file) + " (looked for " +
                              inQuotes(path.string()) + "); the path is relative to the scene file's folder");
        }
        description = spec.file;
        mesh = meshes::loadObj(path, file().parent_path().empty() ? fs::path(".") : file().parent_path());
        break;
      }
    }
  } catch (const JsonFileError&) {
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

Transform SceneReader::parseTransform(const JsonNode& node) const {
  expectObject(node, "{\"translate\": [0, 0, -5], \"rotate\": [45, 0, 1, 0], \"scale\": 2}");
  checkKeys(node, {"translate", "rotate", "scale"});
  Transform transform;
  if (auto n = member(node, "translate")) transform.translate = vec3(*n);
  if (auto n = member(node, "rotate")) {
    const auto v = floats(*n, {4}, "[degrees, axis x, axis y, axis z], e.g. [45, 0, 0, 1]");
    transform.rotate_degrees = v[0];
    transform.rotate_axis = {v[1], v[2], v[3]};
    if (transform.rotate_axis == Vec3(0, 0, 0)) {
      fail(*n, n->path + " has the axis (0, 0, 0); give a nonzero axis, e.g. [" + shortNumber(v[0]) +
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

void SceneReader::parseVertexColors(const JsonNode& node, Object& object) const {
  const auto floats_node = member(node, "colors");
  const auto bytes_node = member(node, "colors_ub");
  const std::size_t vertices = object.mesh.positions.size();
  if (floats_node && bytes_node) {
    failAtKey(*bytes_node, name(node) + " gives both \"colors\" and \"colors_ub\"; keep one of them");
  }
  const auto checkCount = [&](const JsonNode& list, const char* example) {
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
    object.vertex_colors = VertexColors::Floats;
    object.mesh.colors.clear();
    for (std::size_t i = 0; i < vertices; ++i) object.mesh.colors.push_back(color(element(*floats_node, i)));
  } else if (bytes_node) {
    checkCount(*bytes_node, "[[255, 0, 0], [0, 255, 0], [0, 0, 255]]");
    object.vertex_colors = VertexColors::Bytes;
    object.mesh.colors.clear();
    for (std::size_t i = 0; i < vertices; ++i) {
      const JsonNode entry = element(*bytes_node, i);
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

}  // namespace shadelab::detail

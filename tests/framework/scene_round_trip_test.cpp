// The scene writer and reader agree: every scene in the repository (public and
// held-out), and one that sets every key, loads, saves and loads back into the
// same Scene, compared field by field (meshes, colors and texels included).
#include "shadelab/scene.h"
#include "shadelab/scene_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = SHADELAB_SOURCE_ROOT;

// The names of the fields in which `a` and `b` differ ("objects[0].mesh.colors", ...).
class Differences {
 public:
  template <class T>
  void field(const std::string& name, const T& a, const T& b) {
    if (!(a == b)) names_.push_back(name);
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

void compareImages(Differences& d, const std::string& at, const Texture8& a, const Texture8& b) {
  d.field(at + ".width", a.width, b.width);
  d.field(at + ".height", a.height, b.height);
  d.field(at + ".rgba", a.rgba, b.rgba);
}

void compareImageSpecs(Differences& d, const std::string& at, const TextureImageSpec& a, const TextureImageSpec& b) {
  d.field(at + ".source", a.source, b.source);
  d.field(at + ".file", a.file, b.file);
  d.field(at + ".size", std::pair(a.width, a.height), std::pair(b.width, b.height));
  d.field(at + ".squares", a.squares, b.squares);
  d.field(at + ".cells", a.cells, b.cells);
  d.field(at + ".colors", std::pair(a.first, a.second), std::pair(b.first, b.second));
}

void compareMeshes(Differences& d, const std::string& at, const Mesh& a, const Mesh& b) {
  d.field(at + ".primitive", a.primitive, b.primitive);
  d.field(at + ".positions", a.positions, b.positions);
  d.field(at + ".normals", a.normals, b.normals);
  d.field(at + ".texcoords", a.texcoords, b.texcoords);
  d.field(at + ".colors", a.colors, b.colors);
  d.field(at + ".indices", a.indices, b.indices);
}

void compareObjects(Differences& d, const std::string& at, const Object& a, const Object& b) {
  d.field(at + ".mesh_description", a.mesh_description, b.mesh_description);
  const MeshSpec &ma = a.mesh_spec, &mb = b.mesh_spec;
  d.field(at + ".mesh.kind", ma.kind, mb.kind);
  d.field(at + ".mesh.sides", ma.sides, mb.sides);
  d.field(at + ".mesh.stacks", std::pair(ma.stacks, ma.slices), std::pair(mb.stacks, mb.slices));
  d.field(at + ".mesh.nx", std::pair(ma.nx, ma.ny), std::pair(mb.nx, mb.ny));
  d.field(at + ".mesh.radii", std::pair(ma.major_radius, ma.minor_radius), std::pair(mb.major_radius, mb.minor_radius));
  d.field(at + ".mesh.rings", ma.rings, mb.rings);
  d.field(at + ".mesh.file", ma.file, mb.file);
  compareMeshes(d, at + ".mesh", a.mesh, b.mesh);
  d.field(at + ".transform.translate", a.transform.translate, b.transform.translate);
  d.field(at + ".transform.rotate_degrees", a.transform.rotate_degrees, b.transform.rotate_degrees);
  d.field(at + ".transform.rotate_axis", a.transform.rotate_axis, b.transform.rotate_axis);
  d.field(at + ".transform.scale", a.transform.scale, b.transform.scale);
  d.field(at + ".material.ambient", a.material.ambient, b.material.ambient);
  d.field(at + ".material.diffuse", a.material.diffuse, b.material.diffuse);
  d.field(at + ".material.specular", a.material.specular, b.material.specular);
  d.field(at + ".material.emission", a.material.emission, b.material.emission);
  d.field(at + ".material.shininess", a.material.shininess, b.material.shininess);
  d.field(at + ".color", a.color, b.color);
  d.field(at + ".draw", a.draw, b.draw);
  d.field(at + ".normals", a.normals, b.normals);
  d.field(at + ".vertex_colors", a.vertex_colors, b.vertex_colors);
  d.field(at + ".texcoords_from", a.texcoords_from, b.texcoords_from);
  d.field(at + ".texcoord_scale", a.texcoord_scale, b.texcoord_scale);
  d.field(at + ".texcoord_offset", a.texcoord_offset, b.texcoord_offset);
  d.field(at + ".color_material", a.color_material, b.color_material);
  d.field(at + ".mesh.positions", ma.positions, mb.positions);
  d.field(at + ".point_size", a.point_size, b.point_size);
  d.field(at + ".lines", a.lines.has_value(), b.lines.has_value());
  if (a.lines && b.lines) {
    const ex01::LineStyle &la = *a.lines, &lb = *b.lines;
    d.field(at + ".lines.kind", la.kind, lb.kind);
    d.field(at + ".lines.width", la.width, lb.width);
    d.field(at + ".lines.stipple", std::tuple(la.stippled, la.stipple.factor, la.stipple.pattern),
            std::tuple(lb.stippled, lb.stipple.factor, lb.stipple.pattern));
  }
  d.field(at + ".polygon_mode", std::pair(a.polygon_mode, a.polygon_mode_size),
          std::pair(b.polygon_mode, b.polygon_mode_size));
  d.field(at + ".texture", a.texture.has_value(), b.texture.has_value());
  if (!a.texture || !b.texture) return;
  const TextureSpec &ta = *a.texture, &tb = *b.texture;
  d.field(at + ".texture.description", ta.description, tb.description);
  compareImageSpecs(d, at + ".texture.image", ta.source, tb.source);
  compareImages(d, at + ".texture.image", ta.image, tb.image);
  d.field(at + ".texture.rescale_to_power_of_two", ta.rescale_to_power_of_two, tb.rescale_to_power_of_two);
  d.field(at + ".texture.mipmaps", ta.mipmaps, tb.mipmaps);
  d.field(at + ".texture.mag", ta.sampler.mag, tb.sampler.mag);
  d.field(at + ".texture.min", std::pair(ta.sampler.min, ta.sampler.mip), std::pair(tb.sampler.min, tb.sampler.mip));
  d.field(at + ".texture.wrap", std::pair(ta.sampler.wrap_s, ta.sampler.wrap_t),
          std::pair(tb.sampler.wrap_s, tb.sampler.wrap_t));
  d.field(at + ".texture.border", ta.sampler.border, tb.sampler.border);
  d.field(at + ".texture.env", ta.env, tb.env);
  const auto upload = [](const TextureSpec& t) {
    return t.upload ? std::tuple(true, t.upload->components, t.upload->alignment) : std::tuple(false, 0, 0);
  };
  d.field(at + ".texture.upload", upload(ta), upload(tb));
}

void compareLights(Differences& d, const std::string& at, const Light& a, const Light& b) {
  d.field(at + ".position", a.position, b.position);
  d.field(at + ".ambient", a.ambient, b.ambient);
  d.field(at + ".diffuse", a.diffuse, b.diffuse);
  d.field(at + ".specular", a.specular, b.specular);
  d.field(at + ".spot_direction", a.spot_direction, b.spot_direction);
  d.field(at + ".spot_exponent", a.spot_exponent, b.spot_exponent);
  d.field(at + ".spot_cutoff", a.spot_cutoff, b.spot_cutoff);
  d.field(at + ".attenuation",
          std::tuple(a.constant_attenuation, a.linear_attenuation, a.quadratic_attenuation),
          std::tuple(b.constant_attenuation, b.linear_attenuation, b.quadratic_attenuation));
}

std::vector<std::string> differences(const Scene& a, const Scene& b) {
  Differences d;
  d.field("file", a.file, b.file);
  d.field("name", a.name, b.name);
  d.field("exercise", a.exercise, b.exercise);
  d.field("title", a.title, b.title);
  d.field("description", a.description, b.description);
  d.field("size", std::pair(a.width, a.height), std::pair(b.width, b.height));
  d.field("pipeline", a.pipeline, b.pipeline);
  d.field("shade_model", a.shade_model, b.shade_model);
  d.field("specular_model", a.specular_model, b.specular_model);
  d.field("background", a.background, b.background);
  d.field("background_cube_map", a.background_cube_map.has_value(), b.background_cube_map.has_value());
  if (a.background_cube_map && b.background_cube_map) {
    for (std::size_t f = 0; f < 6; ++f) {
      const std::string at = "background_cube_map[" + std::to_string(f) + "]";
      compareImages(d, at, (*a.background_cube_map)[f], (*b.background_cube_map)[f]);
      compareImageSpecs(d, at, a.background_cube_map_images[f], b.background_cube_map_images[f]);
    }
  }
  const Camera &ca = a.camera, &cb = b.camera;
  d.field("camera.projection", ca.projection, cb.projection);
  d.field("camera.box", std::tuple(ca.left, ca.right, ca.bottom, ca.top), std::tuple(cb.left, cb.right, cb.bottom, cb.top));
  d.field("camera.fovy", ca.fovy, cb.fovy);
  d.field("camera.aspect", ca.aspect, cb.aspect);
  d.field("camera.near", ca.near, cb.near);
  d.field("camera.far", ca.far, cb.far);
  d.field("camera.eye", ca.eye, cb.eye);
  d.field("camera.target", ca.target, cb.target);
  d.field("camera.up", ca.up, cb.up);
  d.field("objects.size", a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < std::min(a.objects.size(), b.objects.size()); ++i)
    compareObjects(d, "objects[" + std::to_string(i) + "]", a.objects[i], b.objects[i]);
  d.field("lighting", a.lighting, b.lighting);
  d.field("lights.size", a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < std::min(a.lights.size(), b.lights.size()); ++i)
    compareLights(d, "lights[" + std::to_string(i) + "]", a.lights[i], b.lights[i]);
  d.field("light_model.ambient", a.light_model.ambient, b.light_model.ambient);
  d.field("light_model.local_viewer", a.light_model.local_viewer, b.light_model.local_viewer);
  d.field("light_model.two_side", a.light_model.two_side, b.light_model.two_side);
  d.field("fog", a.fog.has_value(), b.fog.has_value());
  if (a.fog && b.fog) {
    d.field("fog.mode", a.fog->mode, b.fog->mode);
    d.field("fog.density", a.fog->density, b.fog->density);
    d.field("fog.start", a.fog->start, b.fog->start);
    d.field("fog.end", a.fog->end, b.fog->end);
    d.field("fog.color", a.fog->color, b.fog->color);
  }
  d.field("grading", a.grading.has_value(), b.grading.has_value());
  if (a.grading && b.grading) d.field("grading (as written)", a.grading->value(), b.grading->value());
  return d.names();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Saved as if to its own file, and read back from that text.
Scene reloaded(const Scene& scene) { return loadSceneText(scene.file, sceneText(scene, scene.file)); }

std::vector<fs::path> repositoryScenes() {
  std::vector<fs::path> files;
  for (const char* tree : {"exercises", "solutions"}) {
    if (!fs::is_directory(kRoot / tree)) continue;  // a student kit has no solutions/
    for (const auto& exercise : fs::directory_iterator(kRoot / tree)) {
      const fs::path scenes = exercise.path() / "scenes";
      if (!fs::is_directory(scenes)) continue;
      for (const auto& entry : fs::recursive_directory_iterator(scenes))
        if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SceneRoundTrip, EverySceneInTheRepositoryLoadsBackTheSame) {
  const auto files = repositoryScenes();
  bool held_out = false;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    held_out |= file.string().find("/solutions/") != std::string::npos;
    const Scene first = loadScene(file);
    Scene second;
    ASSERT_NO_THROW(second = reloaded(first)) << sceneText(first, first.file);
    EXPECT_EQ(joined(differences(first, second)), "") << sceneText(first, first.file);
  }
  const bool kit = !fs::is_directory(kRoot / "solutions");
  EXPECT_GT(files.size(), kit ? 50u : 100u) << "every scene of the three exercises, public and held-out";
  EXPECT_TRUE(held_out || kit) << "the held-out scenes in solutions/ are part of the round trip";
}

class SceneRoundTripFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    root_ = fs::temp_directory_path() / ("shadelab_round_trip_" + std::to_string(random()));
    fs::create_directories(root_ / "01_color" / "scenes");
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(root_, error);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = root_ / "01_color" / "scenes" / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path root_;
};

// Every key of the schema, each away from its default, so a writer that drops
// any of them fails here even where no repository scene uses it.
constexpr const char* kEveryKey = R"({
  "title": "t", "description": "d", "size": [200, 100], "pipeline": "phong",
  "shade_model": "flat", "specular_model": "phong", "background": [0.1, 0.2, 0.3, 0.5],
  "camera": {"projection": "perspective", "fovy": 30, "near": 0.5, "far": 50,
             "eye": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 0, 1]},
  "background_cube_map": [{"generator": "checkerboard", "size": [2, 2], "squares": 2},
                          {"generator": "gradient", "size": [2, 2], "colors": [[1, 0, 0], [0, 0, 1, 0.5]]},
                          {"generator": "uv_grid", "size": [2, 2], "cells": 4},
                          {"file": "face.ppm"}, {"file": "face.ppm"}, {"file": "face.ppm"}],
  "objects": [
    {"mesh": {"kind": "sphere", "stacks": 5, "slices": 7},
     "transform": {"translate": [1, 2, 3], "rotate": [30, 1, 0, 0], "scale": [1, 2, 3]},
     "material": {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.5, 0.4, 0.3, 0.9], "specular": [1, 1, 1],
                  "emission": [0.1, 0, 0], "shininess": 64},
     "color": [0.3, 0.6, 0.9], "normals": "smooth",
     "texture": {"image": {"generator": "checkerboard", "size": [16, 8], "squares": 4,
                           "colors": [[1, 1, 0], [0, 1, 1]]},
                 "rescale_to_power_of_two": true, "mipmaps": true, "mag": "nearest",
                 "min": "linear_mipmap_nearest", "wrap": ["clamp_to_border", "mirrored_repeat"],
                 "border": [1, 0, 1, 1], "env": "decal"},
     "texcoords": {"scale": [2, 3], "offset": [-0.5, 0.25]}},
    {"mesh": {"kind": "triangle"}, "colors": [[1, 0, 0], [0, 1, 0, 0.5], [0, 0, 1]], "draw": "colored_mesh_3f",
     "transform": {"scale": 0.5}, "normals": "face"},
    {"mesh": {"kind": "quad"}, "colors_ub": [[255, 0, 0], [0, 128, 0], [0, 0, 7], [1, 2, 3]],
     "draw": "colored_mesh_3ub", "texture": {"image": {"file": "face.ppm"}, "wrap": "clamp_to_edge"}},
    {"mesh": {"kind": "torus", "major_radius": 2, "minor_radius": 0.5, "rings": 6, "sides": 5},
     "color_material": "specular"},
    {"mesh": {"kind": "plane", "nx": 2, "ny": 3}, "texture": {"image": {"generator": "uv_grid", "size": [4, 4]},
                                                              "upload": {"format": "rgba", "alignment": 8}},
     "texcoords": "lat_long"},
    {"mesh": {"kind": "polygon", "sides": 5}}, {"mesh": {"kind": "cube"}},
    {"draw": "parallelogram", "color": [1, 0, 0]},
    {"mesh": {"kind": "obj", "file": "tri.obj"}},
    {"mesh": {"kind": "cube"}, "draw": "framework", "color": [0.5, 0.25, 1]}
  ],
  "lighting": true,
  "lights": [{"kind": "spot", "position": [1, 2, 3, 1], "ambient": [0.1, 0.1, 0.1], "diffuse": [0.5, 0.5, 0.5],
              "specular": [0.2, 0.2, 0.2], "spot_direction": [0, -1, 0], "spot_exponent": 10,
              "spot_cutoff": 45, "attenuation": [1, 0.5, 0.25]},
             {"position": [0, 1, 0, 0], "diffuse": [1, 1, 1]}],
  "light_model": {"ambient": [0.3, 0.3, 0.3], "local_viewer": true, "two_side": true},
  "fog": {"mode": "linear", "density": 0.5, "start": 2, "end": 9, "color": [0.1, 0.2, 0.3, 0.4]},
  "grading": {"points": 2, "tolerance": {"channel_threshold": 2, "max_rmse": 4, "why": "w"}}
})";

void writeAssets(const fs::path& scenes) {
  std::ofstream(scenes / "face.ppm", std::ios::binary) << "P3\n2 2\n255\n255 0 0 0 255 0 0 0 255 9 9 9\n";
  std::ofstream(scenes / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
}

TEST_F(SceneRoundTripFiles, ASceneWithEveryKeyLoadsBackTheSame) {
  writeAssets(root_ / "01_color" / "scenes");
  const Scene first = loadScene(write("every_key.json", kEveryKey));
  const Scene second = reloaded(first);
  EXPECT_EQ(joined(differences(first, second)), "") << sceneText(first, first.file);
}

// The comparison itself sees a change in any part, so an empty list means the same scene.
TEST_F(SceneRoundTripFiles, TheComparisonSeesEachChangedField) {
  writeAssets(root_ / "01_color" / "scenes");
  const Scene base = loadScene(write("every_key.json", kEveryKey));
  EXPECT_EQ(joined(differences(base, base)), "");
  const auto changed = [&](auto&& change) {
    Scene copy = base;
    change(copy);
    return joined(differences(base, copy));
  };
  EXPECT_EQ(changed([](Scene& s) { s.shade_model = ex01::ShadeModel::Smooth; }), "shade_model");
  EXPECT_EQ(changed([](Scene& s) { s.camera.up = Vec3(0, 1, 0); }), "camera.up");
  EXPECT_EQ(changed([](Scene& s) { s.objects[1].mesh.colors[1].a = 1; }), "objects[1].mesh.colors");
  EXPECT_EQ(changed([](Scene& s) { s.objects[0].texture->sampler.border.g = 1; }), "objects[0].texture.border");
  EXPECT_EQ(changed([](Scene& s) { s.objects[0].texture->image.rgba[0] ^= 1; }), "objects[0].texture.image.rgba");
  EXPECT_EQ(changed([](Scene& s) { s.lights[0].quadratic_attenuation = 0; }), "lights[0].attenuation");
  EXPECT_EQ(changed([](Scene& s) { s.light_model.two_side = false; }), "light_model.two_side");
  EXPECT_EQ(changed([](Scene& s) { s.objects[3].color_material = ColorMaterialMode::Emission; }),
            "objects[3].color_material");
  EXPECT_EQ(changed([](Scene& s) { s.objects[4].texture->upload->alignment = 2; }), "objects[4].texture.upload");
  EXPECT_EQ(changed([](Scene& s) { s.fog->end = 8; }), "fog.end");
  EXPECT_EQ(changed([](Scene& s) { s.fog.reset(); }), "fog");
  EXPECT_EQ(changed([](Scene& s) { s.background_cube_map_images[2].cells = 8; }), "background_cube_map[2].cells");
  EXPECT_EQ(changed([](Scene& s) { s.grading.reset(); }), "grading");
}

// Generated texture coordinates need an unlit scene, so they are not in kEveryKey.
TEST_F(SceneRoundTripFiles, GeneratedTexcoordsLoadBackTheSame) {
  const Scene first = loadScene(write("texgen.json", R"({"pipeline": "gl", "camera": {"projection": "perspective"},
      "background_cube_map": [{"generator": "uv_grid", "size": [2, 2]}, {"generator": "uv_grid", "size": [2, 2]},
                              {"generator": "uv_grid", "size": [2, 2]}, {"generator": "uv_grid", "size": [2, 2]},
                              {"generator": "uv_grid", "size": [2, 2]}, {"generator": "uv_grid", "size": [2, 2]}],
      "objects": [{"mesh": {"kind": "sphere"}, "texcoords": "reflection_map"},
                  {"mesh": {"kind": "torus"}, "texcoords": "sphere_map",
                   "texture": {"image": {"generator": "checkerboard", "size": [8, 8]}}}]})"));
  ASSERT_EQ(first.objects.at(0).texcoords_from, TexcoordSource::ReflectionMap);
  ASSERT_EQ(first.objects.at(1).texcoords_from, TexcoordSource::SphereMap);
  const Scene second = reloaded(first);
  EXPECT_EQ(joined(differences(first, second)), "") << sceneText(first, first.file);
  Scene changed = first;
  changed.objects[1].texcoords_from = TexcoordSource::ReflectionMap;
  EXPECT_EQ(joined(differences(first, changed)), "objects[1].texcoords_from");
}

// Points and lines need a scene of their own (unlit, nothing filled), so they are not in kEveryKey.
TEST_F(SceneRoundTripFiles, PointsLinesAndPolygonModesLoadBackTheSame) {
  const Scene first = loadScene(write("points_lines.json", R"({"pipeline": "phong", "objects": [
      {"mesh": {"kind": "vertices", "positions": [[0.25, 0.5], [0.5, -0.75, 0.125]]}, "points": {"size": 3.25},
       "color": [1, 0, 0]},
      {"mesh": {"kind": "vertices", "positions": [[0, 0], [0.5, 0.5], [0.75, 0]]},
       "lines": {"kind": "strip", "width": 2.75, "stipple": {"factor": 256, "pattern": 61680}}},
      {"mesh": {"kind": "vertices", "positions": [[0, 0], [0.5, 0.5]]}, "lines": {}},
      {"mesh": {"kind": "sphere", "stacks": 4, "slices": 6}, "polygon_mode": {"mode": "line", "width": 2}},
      {"mesh": {"kind": "torus"}, "polygon_mode": {"mode": "point", "size": 4}}]})"));
  const Scene second = reloaded(first);
  EXPECT_EQ(joined(differences(first, second)), "") << sceneText(first, first.file);
  const auto changed = [&](auto&& change) {
    Scene copy = first;
    change(copy);
    return joined(differences(first, copy));
  };
  EXPECT_EQ(changed([](Scene& s) { s.objects[0].point_size = 2; }), "objects[0].point_size");
  EXPECT_EQ(changed([](Scene& s) { s.objects[1].lines->stipple.pattern = 1; }), "objects[1].lines.stipple");
  EXPECT_EQ(changed([](Scene& s) { s.objects[2].lines->kind = ex01::LineKind::LineLoop; }), "objects[2].lines.kind");
  EXPECT_EQ(changed([](Scene& s) { s.objects[4].polygon_mode_size = 1; }), "objects[4].polygon_mode");
  EXPECT_EQ(changed([](Scene& s) { s.objects[0].mesh_spec.positions[0].x = 1; }), "objects[0].mesh.positions");
}

// Saved into another folder, a relative texture path becomes absolute and still loads.
TEST_F(SceneRoundTripFiles, SavedElsewhereTheTexturesStillLoad) {
  const fs::path scenes = root_ / "01_color" / "scenes";
  writeAssets(scenes);
  const Scene first = loadScene(
      write("tex.json", R"({"pipeline": "phong", "objects": [{"mesh": {"kind": "quad"},
                           "texture": {"image": {"file": "face.ppm"}}}]})"));
  const fs::path elsewhere = root_ / "elsewhere" / "tex.json";
  saveScene(first, elsewhere);
  const Scene second = loadScene(elsewhere);
  ASSERT_TRUE(second.objects.at(0).texture);
  EXPECT_EQ(second.objects[0].texture->image.rgba, first.objects[0].texture->image.rgba);
  EXPECT_EQ(fs::path(second.objects[0].texture->source.file), fs::absolute(scenes / "face.ppm"));

  const Scene with_obj = loadScene(write("obj.json", R"({"objects": [{"mesh": {"kind": "obj", "file": "tri.obj"}}]})"));
  EXPECT_THROW(saveScene(with_obj, elsewhere), std::runtime_error) << "an OBJ mesh must stay in the scene's folder";
}

}  // namespace
}  // namespace shadelab

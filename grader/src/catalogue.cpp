#include "shadelab/grader/catalogue.h"

#include <fnmatch.h>

#include <algorithm>
#include <set>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {
void collect(const fs::path& tree, Visibility visibility, std::vector<SceneEntry>& out) {
  if (!fs::is_directory(tree)) return;
  for (const auto& exercise : fs::directory_iterator(tree)) {
    const fs::path scenes = exercise.path() / "scenes";
    if (!fs::is_directory(scenes)) continue;
    for (const auto& file : fs::directory_iterator(scenes)) {
      if (file.path().extension() != ".json") continue;
      SceneEntry e;
      e.file = file.path();
      e.exercise = exercise.path().filename().string();
      e.name = file.path().stem().string();
      e.reference = exercise.path() / "refs" / (e.name + ".png");
      e.visibility = visibility;
      out.push_back(std::move(e));
    }
  }
}
}  // namespace

std::vector<SceneEntry> discoverScenes(const fs::path& root, bool include_held_out) {
  std::vector<SceneEntry> entries;
  collect(root / "exercises", Visibility::Public, entries);
  if (include_held_out) collect(root / "solutions", Visibility::Hidden, entries);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.id() < b.id(); });
  return entries;
}

std::vector<SceneEntry> filterScenes(const std::vector<SceneEntry>& entries,
                                     const std::vector<std::string>& patterns) {
  if (patterns.empty()) return entries;
  std::vector<SceneEntry> kept;
  for (const auto& e : entries)
    for (const auto& p : patterns)
      if (fnmatch(p.c_str(), e.id().c_str(), 0) == 0 || fnmatch(p.c_str(), e.name.c_str(), 0) == 0 ||
          fnmatch(p.c_str(), e.exercise.c_str(), 0) == 0) {
        kept.push_back(e);
        break;
      }
  return kept;
}

std::vector<std::string> requiredFunctions(const Scene& scene) {
  std::vector<std::string> calls;
  auto need = [&](const std::string& f) {
    if (std::find(calls.begin(), calls.end(), f) == calls.end()) calls.push_back(f);
  };
  const bool flat = scene.shade_model == ex01::ShadeModel::Flat;
  if (scene.pipeline == Pipeline::Gl && flat) need("EX1.4 setShadeModel");
  const bool gl = scene.pipeline == Pipeline::Gl;
  bool textured = false;
  for (const auto& o : scene.objects) {
    if (!o.texture) continue;
    textured = true;
    if (o.texture->rescale_to_power_of_two) {
      need("EX3.7 nearestPowerOfTwo");
      need("EX3.8 scaleImage");
    }
    if (o.texture->mipmaps) need("EX3.4 halveTexture");
    if (o.sphere_mapping) need("EX3.9 sphereMapping");
    if (gl) {
      for (const char* f : {"EX3.12 createTexture", "EX3.13 setTextureEnvironment", "EX3.14 drawTexturedMesh"}) need(f);
    } else {
      for (const char* f : {"EX3.5 levelOfDetail", "EX3.6 sampleTexture", "EX3.10 textureEnvironment"}) need(f);
    }
  }
  if (scene.background_cube_map) need(gl ? "EX3.15 createCubeMap" : "EX3.11 cubeMapFace");
  if (scene.lighting) {
    for (const auto& o : scene.objects) {
      if (o.normals == NormalSource::Face) need("EX2.8 faceNormal");
      if (o.normals == NormalSource::Smooth) need("EX2.9 smoothNormals");
    }
    if (scene.pipeline == Pipeline::Gl) {
      for (const char* f : {"EX2.11 enableLighting", "EX2.12 setLightModel", "EX2.13 setLight", "EX2.14 setMaterial"})
        need(f);
      if (std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return !o.texture; }))
        need("EX2.15 drawLitMesh");
    } else {
      need("EX2.10 normalMatrix");
      need("EX2.7 shade");
      // shade() is built from the term functions; a scene exercises the ones its lights use.
      need("EX2.2 lambert");
      need(scene.specular_model == ex02::SpecularModel::Blinn ? "EX2.4 blinnSpecular" : "EX2.3 phongSpecular");
      if (scene.specular_model == ex02::SpecularModel::Phong) need("EX2.1 reflect");
      for (const auto& l : scene.lights)
        if (l.position.w != 0) {
          need("EX2.5 distanceAttenuation");
          if (l.spot_cutoff != 180) need("EX2.6 spotlightFactor");
        }
    }
    return calls;
  }
  if (scene.pipeline == Pipeline::Gl) {
    for (const auto& o : scene.objects)
      if (!o.texture) switch (o.draw) {
        case GlDraw::Parallelogram: need("EX1.1 drawParallelogram"); break;
        case GlDraw::ColoredMesh3f: need("EX1.2 drawColoredMesh3f"); break;
        case GlDraw::ColoredMesh3ub:
          need("EX1.3 drawColoredMesh3ub");
          need("EX1.5 floatToUnorm8");
          break;
      }
  } else if (scene.pipeline == Pipeline::Phong && !textured) {
    need(flat ? "EX1.7 provokingVertex" : "EX1.8 interpolateSmooth");
  }
  return calls;
}

}  // namespace shadelab::grader

#include "sweep/parameters.h"

#include "shadelab/scene_names.h"
#include "shadelab/scene_writer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadelab::grader::sweeps {

namespace {

using Values = std::vector<std::string>;

// The largest side a sweep renders at (the converged render included): 16 MP.
constexpr int kMaxSide = 4096;
// Converged meshes stop here: finer is no longer visible at these image sizes.
constexpr int kMaxSubdivisions = 256;
constexpr double kMaxTessellation = 16;  // the largest factor tessellation takes

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

double number(const std::string& value, const char* knob, double lo, double hi) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(v >= lo && v <= hi))
    throw std::invalid_argument(std::string(knob) + " takes numbers from " + shortNumber(lo) + " to " + shortNumber(hi) +
                                "; got \"" + value + "\"");
  return v;
}


double largest(const Values& values) {
  double m = 0;
  for (const auto& v : values) m = std::max(m, std::stod(v));
  return m;
}

template <class E, std::size_t N>
E named(const EnumName<E> (&table)[N], const std::string& value, const char* knob) {
  if (auto v = scene_names::valueOf(table, value)) return *v;
  std::string names;
  for (const auto& row : table) names += (names.empty() ? "" : ", ") + std::string(row.name);
  throw std::invalid_argument(std::string(knob) + " takes " + names + "; got \"" + value + "\"");
}

bool subdividable(const Object& o) {
  using K = MeshSpec::Kind;
  const K k = o.mesh_spec.kind;
  return (k == K::Sphere || k == K::Torus || k == K::Plane) && o.vertex_colors == VertexColors::Uniform;
}
bool textured(const Object& o) { return o.texture.has_value(); }
bool generatedTexture(const Object& o) {
  return o.texture && o.texture->source.source != TextureImageSpec::Source::File;
}

bool anyObject(const Scene& s, bool (*test)(const Object&)) { return std::any_of(s.objects.begin(), s.objects.end(), test); }

// The subdivision counts a factor multiplies, per mesh kind.
std::vector<int*> subdivisions(MeshSpec& m) {
  switch (m.kind) {
    case MeshSpec::Kind::Sphere: return {&m.stacks, &m.slices};
    case MeshSpec::Kind::Torus: return {&m.rings, &m.sides};
    case MeshSpec::Kind::Plane: return {&m.nx, &m.ny};
    default: return {};
  }
}

int largestSide(const Scene& s) { return std::max(s.width, s.height); }

Values none(const Scene&) { return {}; }
bool always(const Scene&) { return true; }
bool lit(const Scene& s) { return s.lighting; }

// In the order of the table's columns; the chart colours its points by the first swept.
const std::vector<Knob> kKnobs = {
    {"pipeline", "which code shades: gl (the GL track; Mesa lights per vertex), gouraud (your C++ per vertex), phong (your C++ per pixel)",
     always,
     [](const Scene& s) -> Values {
       if (sceneKind(s) != "lighting" || usesLooks(s)) return {};  // looks: gl only (docs/scenes.md)
       if (s.pipeline == Pipeline::Gl) return {"gl", "gouraud", "phong"};
       return {"gouraud", "phong"};
     },
     [](const Scene&, const Values&) -> std::string { return "phong"; },
     [](Scene& s, const std::string& v) { s.pipeline = named(scene_names::kPipelines, v, "pipeline"); }},

    {"specular", "the specular model, blinn or phong (the converged render keeps the scene's own)", lit, none,
     [](const Scene& s, const Values&) -> std::string {
       return std::string(scene_names::nameOf(scene_names::kSpecularModels, s.specular_model));
     },
     [](Scene& s, const std::string& v) { s.specular_model = named(scene_names::kSpecularModels, v, "specular"); }},

    {"min_filter",
     "GL_TEXTURE_MIN_FILTER of every texture: nearest, linear, or <nearest|linear>_mipmap_<nearest|linear> (mipmaps made with your EX3.4)",
     [](const Scene& s) { return anyObject(s, textured); },
     [](const Scene& s) -> Values {
       if (sceneKind(s) != "texture") return {};
       Values v;
       for (const auto& row : scene_names::kMinFilters) v.emplace_back(row.name);
       return v;
     },
     [](const Scene&, const Values&) -> std::string { return "linear_mipmap_linear"; },
     [](Scene& s, const std::string& v) {
       const auto [filter, mip] = named(scene_names::kMinFilters, v, "min_filter");
       for (Object& o : s.objects)
         if (o.texture) o.texture->sampler.min = filter, o.texture->sampler.mip = mip, o.texture->mipmaps = mip != MipFilter::None;
     }},

    {"mag_filter", "GL_TEXTURE_MAG_FILTER of every texture: nearest or linear", [](const Scene& s) { return anyObject(s, textured); },
     none, [](const Scene&, const Values&) -> std::string { return "linear"; },
     [](Scene& s, const std::string& v) {
       const Filter f = named(scene_names::kMagFilters, v, "mag_filter");
       for (Object& o : s.objects)
         if (o.texture) o.texture->sampler.mag = f;
     }},

    {"rescale", "on: every texture rescaled to powers of two by your EX3.7/EX3.8 before upload; off: uploaded as it is",
     [](const Scene& s) { return anyObject(s, textured); },
     [](const Scene& s) -> Values {
       if (sceneKind(s) != "texture") return {};
       for (const Object& o : s.objects)
         if (o.texture && o.texture->rescale_to_power_of_two) return {"on", "off"};
       return {};
     },
     [](const Scene&, const Values&) -> std::string { return "off"; },
     [](Scene& s, const std::string& v) {
       if (v != "on" && v != "off") throw std::invalid_argument("rescale takes on or off; got \"" + v + "\"");
       for (Object& o : s.objects)
         if (o.texture) o.texture->rescale_to_power_of_two = v == "on";
     }},

    {"tessellation",
     "a factor on every generated sphere's, torus's and plane's subdivisions (0.0625 to 16); meshes with per-vertex colours keep theirs",
     [](const Scene& s) { return anyObject(s, subdividable); },
     [](const Scene& s) -> Values {
       if (sceneKind(s) != "lighting") return {};
       return {"0.25", "0.5", "1", "2", "4"};
     },
     [](const Scene& s, const Values& values) -> std::string {
       // Four times the finest swept, as far as kMaxSubdivisions allows.
       double most = 1;
       for (const Object& o : s.objects)
         if (subdividable(o)) {
           MeshSpec spec = o.mesh_spec;  // a copy of the counts, not of the mesh
           for (int* n : subdivisions(spec)) most = std::max(most, double(*n));
         }
       return shortNumber(
           std::max(largest(values), std::min({4 * largest(values), kMaxSubdivisions / most, kMaxTessellation})));
     },
     [](Scene& s, const std::string& v) {
       const double f = number(v, "tessellation", 0.0625, kMaxTessellation);
       for (Object& o : s.objects)
         if (subdividable(o))
           for (int* n : subdivisions(o.mesh_spec)) {
             const int least = n == &o.mesh_spec.slices || o.mesh_spec.kind == MeshSpec::Kind::Torus ? 3
                               : o.mesh_spec.kind == MeshSpec::Kind::Sphere                        ? 2
                                                                                                   : 1;
             *n = std::max(least, int(std::lround(*n * f)));
           }
     }},

    {"texture_size", "a factor on every generated texture's width and height (0.0625 to 8; the pattern stays, its texels change)",
     [](const Scene& s) { return anyObject(s, generatedTexture); }, none,
     [](const Scene& s, const Values& values) -> std::string {
       int side = 1;
       for (const Object& o : s.objects)
         if (generatedTexture(o)) side = std::max({side, o.texture->source.width, o.texture->source.height});
       return shortNumber(std::max(largest(values), std::min(2 * largest(values), 2048.0 / side)));
     },
     [](Scene& s, const std::string& v) {
       const double f = number(v, "texture_size", 0.0625, 8);
       for (Object& o : s.objects)
         if (generatedTexture(o)) {
           TextureImageSpec& t = o.texture->source;
           t.width = std::max(1, int(std::lround(t.width * f)));
           t.height = std::max(1, int(std::lround(t.height * f)));
         }
     }},

    {"size", "the image's size as a share of the scene's (0.125 to 1), shown scaled up to the scene's size", always,
     [](const Scene& s) -> Values {
       if (sceneKind(s) != "colour") return {};
       return {"0.25", "0.5", "1"};
     },
     [](const Scene&, const Values&) -> std::string { return "1"; },
     [](Scene& s, const std::string& v) {
       const double f = number(v, "size", 0.125, 1);
       s.width = std::max(1, int(std::lround(s.width * f)));
       s.height = std::max(1, int(std::lround(s.height * f)));
     }},

    {"supersampling", "render k x k pixels per pixel and average them (an integer, 1 to 8)", always,
     [](const Scene& s) -> Values {
       Values v = {"1", "2", "4"};
       if (largestSide(s) * 4 > kMaxSide) v.pop_back();
       return v;
     },
     [](const Scene& s, const Values& values) -> std::string {
       const int fits = std::max(1, std::min(8, kMaxSide / 2 / largestSide(s)));  // converged side at most 2048
       return std::to_string(std::max(int(largest(values)), std::min(2 * int(largest(values)), fits)));
     },
     [](Scene& s, const std::string& v) {
       const int k = int(number(v, "supersampling", 1, 8));
       if (std::to_string(k) != v) throw std::invalid_argument("supersampling takes integers 1 to 8; got \"" + v + "\"");
       if (largestSide(s) * k > kMaxSide)
         throw std::invalid_argument("supersampling " + v + " would render " + std::to_string(largestSide(s) * k) +
                                     " pixels wide; at most " + std::to_string(kMaxSide));
       s.width *= k, s.height *= k;
     }},
};

}  // namespace

const std::vector<Knob>& knobs() { return kKnobs; }

const Knob* findKnob(const std::string& name) {
  for (const Knob& k : kKnobs)
    if (name == k.name) return &k;
  return nullptr;
}

std::string sceneKind(const Scene& scene) {
  if (anyObject(scene, textured)) return "texture";
  return scene.lighting ? "lighting" : "colour";
}

Scene configured(const Scene& scene, const Settings& settings) {
  Scene s = scene;
  // The image-size knobs multiply: size first, then supersampling on top.
  Settings ordered = settings;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first == "size" && b.first != "size"; });
  for (const auto& [name, value] : ordered) {
    const Knob* knob = findKnob(name);
    if (!knob) throw std::invalid_argument("no sweep parameter \"" + name + "\"");
    knob->apply(s, value);
  }
  return loadSceneText(scene.file, sceneText(s, scene.file));
}

int supersamplingOf(const Settings& settings) {
  for (const auto& [name, value] : settings)
    if (name == "supersampling") return std::stoi(value);
  return 1;
}

}  // namespace shadelab::grader::sweeps

// Framework internals: students need not read this.
// The scene model: what one JSON scene file describes. Every field has the GL 2.1
// default (docs/gl-numerics.md §1.6) so a scene file may omit it.
#pragma once

#include "shadelab/api/ex01_color.h"
#include "shadelab/api/ex02_lighting.h"
#include "shadelab/api/ex03_texture.h"
#include "shadelab/api/ex04_fog.h"
#include "shadelab/api/lighting_types.h"
#include "shadelab/api/mesh.h"
#include "shadelab/json_reader.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

enum class Pipeline {
  Gl,       // the student's GL-track code draws; Mesa shades
  Gouraud,  // the student's C++ shades per vertex; GL interpolates
  Phong,    // the framework rasterizes a G-buffer; the student's C++ shades per pixel
};

struct Camera {
  enum class Projection { Orthographic, Perspective };
  Projection projection = Projection::Orthographic;
  // Orthographic: the glOrtho box. The default, glOrtho(-1,1,-1,1,-1,1), keeps x and y
  // as GL's identity projection would and flips z, so nearer objects win the depth test.
  float left = -1, right = 1, bottom = -1, top = 1;
  // Perspective: gluPerspective's vertical field of view in degrees.
  float fovy = 45;
  float aspect = 1;  // width / height of the image; loadScene sets it from the scene's size
  float near = -1, far = 1;  // ortho default (identity); perspective default 0.1/100
  // gluLookAt; the default leaves the modelview at identity.
  Vec3 eye{0, 0, 0}, target{0, 0, -1}, up{0, 1, 0};

  Mat4 projectionMatrix() const;
  Mat4 viewMatrix() const;
};

// Applied as glTranslate(translate) * glRotate(rotate) * glScale(scale).
struct Transform {
  Vec3 translate{0, 0, 0};
  float rotate_degrees = 0;
  Vec3 rotate_axis{0, 0, 1};
  Vec3 scale{1, 1, 1};

  Mat4 matrix() const;
};

// Which of the student's GL-track functions draws an object in the `gl` pipeline.
enum class GlDraw {
  Parallelogram,   // ex01::drawParallelogram(object color)
  ColoredMesh3f,   // ex01::drawColoredMesh3f(mesh)
  ColoredMesh3ub,  // ex01::drawColoredMesh3ub(mesh)
  Framework,       // the framework draws the mesh in the object's one color, in every
                   // pipeline: a scene that grades none of exercise 01 (e.g. fog) needs none of it
};

// Where a lit object's vertex normals come from.
enum class NormalSource {
  Mesh,    // the generator's or the OBJ file's
  Face,    // the student's faceNormal per triangle (EX2.8), vertices unshared
  Smooth,  // the student's smoothNormals (EX2.9)
};

// Where an object's mesh comes from, as the scene file says (the writer writes it back).
struct MeshSpec {
  enum class Kind { Parallelogram, Triangle, Quad, Polygon, Cube, Sphere, Plane, Torus, Obj };
  Kind kind = Kind::Parallelogram;
  int sides = 16;                   // polygon (required there), torus
  int stacks = 16, slices = 32;     // sphere
  int nx = 1, ny = 1;               // plane
  float major_radius = 1, minor_radius = 0.25f;
  int rings = 32;                   // torus
  std::string file;                 // obj: relative to the scene file's folder
};

// Where a texture image comes from: a file or a generator with its parameters.
struct TextureImageSpec {
  enum class Source { File, Checkerboard, UvGrid, Gradient };
  Source source = Source::Checkerboard;
  std::string file;  // as written: relative to the scene file's folder, or absolute
  int width = 64, height = 64;
  int squares = 8;  // checkerboard
  int cells = 8;    // uv grid
  Color4 first{1, 1, 1, 1}, second{0, 0, 0, 1};  // checkerboard, gradient
};

// An object's texture as the scene file describes it; the pipelines build the
// texture GL receives from it with the student's functions (rescaling, mipmaps).
// "upload": the image handed over as client pixels (PixelRows) of this format
// and row alignment, unpacked by the student's EX3.16/EX3.17 or uploaded by
// EX3.18, instead of the RGBA levels EX3.12 receives.
struct PixelUpload {
  int components = 3;  // "rgb" 3, "rgba" 4
  int alignment = 4;   // 1, 2, 4 or 8: how the framework writes the rows
};

struct TextureSpec {
  std::string description;  // "checkerboard 64x64", a file name, ...
  TextureImageSpec source;
  Texture8 image;           // row 0 = t = 0
  bool rescale_to_power_of_two = false;  // EX3.7 + EX3.8 before upload
  bool mipmaps = false;                  // levels by EX3.4 down to 1x1
  SamplerState sampler;
  EnvMode env = EnvMode::Modulate;
  std::optional<PixelUpload> upload;  // one level, as given (no mipmaps, no rescaling)
};

// Which key gave an object's per-vertex colors (Mesh::colors holds them all).
enum class VertexColors {
  Uniform,  // none: every vertex has the object's color
  Floats,   // "colors"
  Bytes,    // "colors_ub", integers / 255
};

struct Object {
  std::string mesh_description;  // e.g. "sphere 16x32" or "teapot.obj", for reports
  MeshSpec mesh_spec;
  Mesh mesh;                     // generated or loaded by loadScene
  Transform transform;
  Material material;
  Color4 color{1, 1, 1, 1};  // the object's single color (glColor), when it has no per-vertex colors
  GlDraw draw = GlDraw::ColoredMesh3f;  // unlit gl scenes; lit ones use ex02::drawLitMesh
  NormalSource normals = NormalSource::Mesh;
  VertexColors vertex_colors = VertexColors::Uniform;
  std::optional<TextureSpec> texture;
  bool lat_long_mapping = false;  // phong pipeline: (s,t) per pixel from the student's latLongMapping (EX3.9)
  // "texcoords": "sphere_map" | "reflection_map": GL generates them per vertex
  // (EX3.19-EX3.21). A sphere map samples the object's texture; a reflection
  // map mirrors the scene's background cube map.
  TexGenMode texgen = TexGenMode::None;
  // "texcoords": {"scale", "offset"}, already applied to mesh.texcoords.
  Vec2 texcoord_scale{1, 1}, texcoord_offset{0, 0};
  // "color_material": which material colors follow the vertex colors (lit
  // scenes). In a scene where any object has one, the others count as None.
  std::optional<ColorMaterialMode> color_material;
};

// The colour material mode an object is drawn with: None where it gives none.
inline ColorMaterialMode colorMaterialOf(const Object& object) {
  return object.color_material.value_or(ColorMaterialMode::None);
}

// A light's "kind" in a scene file: GL has none, only a position's w and a cutoff.
enum class LightKind { Directional, Point, Spot };

// GL's defaults for GL_LIGHT0 + index: LIGHT0 alone has white diffuse and specular.
Light defaultLight(std::size_t index);

struct Scene;
// Whether a lit scene uses colour material ("color_material" on any object):
// then every object's vertex colors go through the student's colorMaterial
// (EX2.16) or setColorMaterial (EX2.17), None where an object gives no mode.
bool usesColorMaterial(const Scene& scene);

struct Scene {
  std::filesystem::path file;   // the JSON file it was loaded from
  std::string name;             // file stem, e.g. "parallelogram_red"
  std::string exercise;         // folder name, e.g. "01_color"
  std::string title;            // one line for reports
  std::string description;      // what the scene checks, for students
  int width = 256, height = 256;
  Pipeline pipeline = Pipeline::Gl;
  ex01::ShadeModel shade_model = ex01::ShadeModel::Smooth;
  ex02::SpecularModel specular_model = ex02::SpecularModel::Blinn;
  Color4 background{0, 0, 0, 1};
  std::optional<std::array<Texture8, 6>> background_cube_map;  // faces in CubeFace order
  std::array<TextureImageSpec, 6> background_cube_map_images;   // where each face comes from
  Camera camera;
  std::vector<Object> objects;
  bool lighting = false;
  std::vector<Light> lights;  // at most 8, in GL_LIGHT0.. order
  LightModel light_model;
  std::optional<ex04::Fog> fog;  // GL_FOG enabled with this state; absent: disabled (GL's default)
  // The file's "grading" as written, with its place in the file: the grader reads
  // it (shadelab/grader/tolerance.h), the writer writes it back. Absent when not given.
  std::optional<JsonSection> grading;

  std::string id() const { return exercise + "/" + name; }
};

// A problem with a scene file: where it is and what to do about it.
using SceneError = JsonFileError;

// Loads and validates one scene file (the schema: docs/scenes.md). `exercise`
// is the name of the folder above scenes/. Throws SceneError.
Scene loadScene(const std::filesystem::path& file);
// The same for a scene's text, as if it were the file `file` (relative paths in
// it start at file's folder): how an edited scene is checked.
Scene loadSceneText(const std::filesystem::path& file, std::string text);

}  // namespace shadelab

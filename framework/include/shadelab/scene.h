// Framework internals: students need not read this.
// The scene model: what one JSON scene file describes. Every field has the GL 2.1
// default (docs/gl-numerics.md §1.6) so a scene file may omit it.
#pragma once

#include "shadelab/api/ex01_color.h"
#include "shadelab/api/ex02_lighting.h"
#include "shadelab/api/ex03_texture.h"
#include "shadelab/api/lighting_types.h"
#include "shadelab/api/mesh.h"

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

enum class Visibility { Public, Hidden };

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
};

// Where a lit object's vertex normals come from.
enum class NormalSource {
  Mesh,    // the generator's or the OBJ file's
  Face,    // the student's faceNormal per triangle (EX2.8), vertices unshared
  Smooth,  // the student's smoothNormals (EX2.9)
};

// An object's texture as the scene file describes it; the pipelines build the
// texture GL receives from it with the student's functions (rescaling, mipmaps).
struct TextureSpec {
  std::string description;  // "checkerboard 64x64", a file name, ...
  Texture8 image;           // row 0 = t = 0
  bool rescale_to_power_of_two = false;  // EX3.7 + EX3.8 before upload
  bool mipmaps = false;                  // levels by EX3.4 down to 1x1
  SamplerState sampler;
  EnvMode env = EnvMode::Modulate;
};

struct Object {
  std::string mesh_description;  // e.g. "sphere 16x32" or "teapot.obj", for reports
  Mesh mesh;                     // generated or loaded by loadScene
  Transform transform;
  Material material;
  Color4 color{1, 1, 1, 1};  // the object's single color (glColor), when it has no per-vertex colors
  GlDraw draw = GlDraw::ColoredMesh3f;  // unlit gl scenes; lit ones use ex02::drawLitMesh
  NormalSource normals = NormalSource::Mesh;
  std::optional<TextureSpec> texture;
  bool sphere_mapping = false;  // phong pipeline: (s,t) per pixel from the student's sphereMapping (EX3.9)
};

// How close a render must be to its reference (docs/grading.md). Each
// exercise's defaults live in exercises/NN_name/grading.json; a scene's
// "grading.tolerance" overrides them field by field.
struct Tolerance {
  int channel_threshold = 1;           // max |actual - expected| per channel, in 8-bit steps
  int position_tolerance = 1;          // px: a pixel also matches one within +-N px, in both images (dEQP)
  double max_failing_fraction = 0;     // share of pixels allowed above the threshold
  double max_rmse = 3;                 // bound on the matched RMSE, 8-bit steps: a blank image cannot pass
  double zero_credit_fraction = 0.01;  // partial credit falls linearly to 0 at this failing share
  std::string why;                     // why this scene departs from its exercise's defaults
};

struct Grading {
  double points = 1;
  Tolerance tolerance;
  Visibility visibility = Visibility::Public;
};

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
  Camera camera;
  std::vector<Object> objects;
  bool lighting = false;
  std::vector<Light> lights;  // at most 8, in GL_LIGHT0.. order
  LightModel light_model;
  Grading grading;

  std::string id() const { return exercise + "/" + name; }
};

// A problem with a scene file: where it is and what to do about it.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::filesystem::path file, int line, int column, const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::filesystem::path file_;
  int line_, column_;
};

// Loads and validates one scene file. `exercise` defaults to the name of the
// folder above scenes/. Throws SceneError.
Scene loadScene(const std::filesystem::path& file);

// An exercise's grading defaults (exercises/NN_name/grading.json) for a scene
// file, public or held-out; the file may be absent (then the built-in ones).
std::filesystem::path gradingDefaultsFile(const std::filesystem::path& scene_file);
Grading loadGradingDefaults(const std::filesystem::path& file);

}  // namespace shadelab

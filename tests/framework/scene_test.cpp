// Framework internals: students need not read this.
// loadScene: the defaults, the parsing of every field, and every error with its
// line and column. Each scene is written to a temporary 01_color/scenes/ folder.
#include "shadelab/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <initializer_list>
#include <ostream>
#include <random>
#include <string>

#include "../support/child_run.h"
#include "shadelab/meshes.h"

#include <sys/stat.h>

namespace glm {
// Readable failure messages for GLM values.
template <length_t L, typename T, qualifier Q>
void PrintTo(const vec<L, T, Q>& v, std::ostream* os) {
  *os << "(";
  for (length_t i = 0; i < L; ++i) *os << (i ? ", " : "") << v[i];
  *os << ")";
}
template <typename T, qualifier Q>
void PrintTo(const mat<4, 4, T, Q>& m, std::ostream* os) {
  *os << "[";
  for (length_t row = 0; row < 4; ++row) {
    for (length_t col = 0; col < 4; ++col) *os << (col ? " " : row ? "; " : "") << m[col][row];
  }
  *os << "]";
}
}  // namespace glm

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class SceneLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    root_ = fs::temp_directory_path() /
            ("shadelab_scene_test_" + std::to_string(random()) + "_" + std::to_string(random()));
    scenes_ = root_ / "01_color" / "scenes";
    fs::create_directories(scenes_);
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(root_, error);
  }

  fs::path write(const std::string& text, const fs::path& relative = "scene.json") const {
    const fs::path path = scenes_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Loads `text`; a SceneError fails the test, showing the input.
  Scene load(const std::string& text) const {
    try {
      return loadScene(write(text));
    } catch (const SceneError& error) {
      ADD_FAILURE() << "unexpected SceneError: " << error.what() << "\ninput:\n" << text;
      return Scene{};
    }
  }

  struct Failure {
    int line = -1, column = -1;
    std::string message;
  };
  Failure failure(const std::string& text) const {
    try {
      loadScene(write(text));
    } catch (const SceneError& error) {
      return {error.line(), error.column(), error.what()};
    }
    ADD_FAILURE() << "expected a SceneError, but the scene loaded; input:\n" << text;
    return {};
  }

  // Loading `text` must fail at line:column with a message that mentions each of `mentions`.
  void expectError(const std::string& text, int line, int column,
                   std::initializer_list<std::string> mentions) const {
    const Failure f = failure(text);
    EXPECT_EQ(f.line, line) << "message: " << f.message << "\ninput:\n" << text;
    EXPECT_EQ(f.column, column) << "message: " << f.message << "\ninput:\n" << text;
    for (const std::string& mention : mentions) {
      EXPECT_NE(f.message.find(mention), std::string::npos)
          << "the message should mention " << mention << "\nmessage: " << f.message << "\ninput:\n"
          << text;
    }
  }

  fs::path root_, scenes_;
};

// Elementwise within 1e-6 relative: a constant-folded tan() may differ from libm's by an ulp.
void expectNear(const Mat4& actual, const Mat4& expected) {
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      EXPECT_NEAR(actual[col][row], expected[col][row], 1e-6 * (1 + std::abs(expected[col][row])))
          << "element [col " << col << "][row " << row << "]";
    }
  }
}

// A scene with one object whose fields are `object_fields`.
std::string withObject(const std::string& object_fields) {
  return "{\"objects\": [{" + object_fields + "}]}";
}

// A scene with one light whose fields are `light_fields`.
std::string withLight(const std::string& light_fields) { return "{\"lights\": [{" + light_fields + "}]}"; }

// ---- the error type ---------------------------------------------------------------

TEST_F(SceneLoader, ErrorMessageIsFileLineColumn) {
  const SceneError located("a/b.json", 3, 7, "bad value");
  EXPECT_STREQ(located.what(), "a/b.json:3:7: error: bad value");
  EXPECT_EQ(located.file(), fs::path("a/b.json"));
  EXPECT_EQ(located.line(), 3);
  EXPECT_EQ(located.column(), 7);
  EXPECT_STREQ(SceneError("a/b.json", 0, 0, "gone").what(), "a/b.json: error: gone");
}

TEST_F(SceneLoader, ThrownErrorNamesTheSceneFile) {
  const fs::path path = write("{\n  \"pipeline\": 3\n}");
  try {
    loadScene(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ":2:15: error: ", 0), 0u) << error.what();
  }
}

TEST_F(SceneLoader, MissingSceneFileHasNoPosition) {
  const fs::path path = scenes_ / "missing.json";
  try {
    loadScene(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()), path.string() + ": error: no such scene file");
  }
}

// ---- defaults -------------------------------------------------------------------

TEST_F(SceneLoader, EmptyObjectGivesGlDefaults) {
  const Scene s = load("{}");
  EXPECT_EQ(s.file, scenes_ / "scene.json");
  EXPECT_EQ(s.name, "scene");
  EXPECT_EQ(s.exercise, "01_color");
  EXPECT_EQ(s.id(), "01_color/scene");
  EXPECT_EQ(s.title, "");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.width, 256);
  EXPECT_EQ(s.height, 256);
  EXPECT_EQ(s.pipeline, Pipeline::Gl);
  EXPECT_EQ(s.shade_model, ex01::ShadeModel::Smooth);
  EXPECT_EQ(s.background, Color4(0, 0, 0, 1));

  EXPECT_EQ(s.camera.projection, Camera::Projection::Orthographic);
  EXPECT_EQ(s.camera.left, -1);
  EXPECT_EQ(s.camera.right, 1);
  EXPECT_EQ(s.camera.bottom, -1);
  EXPECT_EQ(s.camera.top, 1);
  EXPECT_EQ(s.camera.near, -1);
  EXPECT_EQ(s.camera.far, 1);
  EXPECT_EQ(s.camera.aspect, 1);
  EXPECT_EQ(s.camera.projectionMatrix(), glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -1.0f, 1.0f));
  EXPECT_EQ(s.camera.viewMatrix(), Mat4(1));

  EXPECT_TRUE(s.objects.empty());
  EXPECT_FALSE(s.lighting);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.light_model.ambient, Color4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_FALSE(s.light_model.local_viewer);
  EXPECT_FALSE(s.light_model.two_side);

  EXPECT_FALSE(s.grading.has_value()) << "no \"grading\": the grader takes the exercise's defaults";
}

TEST_F(SceneLoader, ObjectDefaultsAreGlMaterialAndWhite) {
  const Scene s = load(withObject(R"("mesh": {"kind": "triangle"})"));
  ASSERT_EQ(s.objects.size(), 1u);
  const Object& o = s.objects[0];
  EXPECT_EQ(o.material.ambient, Color4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_EQ(o.material.diffuse, Color4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(o.material.specular, Color4(0, 0, 0, 1));
  EXPECT_EQ(o.material.emission, Color4(0, 0, 0, 1));
  EXPECT_EQ(o.material.shininess, 0);
  EXPECT_EQ(o.color, Color4(1, 1, 1, 1));
  EXPECT_EQ(o.draw, GlDraw::ColoredMesh3f);
  EXPECT_EQ(o.transform.matrix(), Mat4(1));
  EXPECT_EQ(o.mesh.colors, std::vector<Color4>(3, Color4(1, 1, 1, 1)));
}

TEST_F(SceneLoader, LightZeroAndLightOneDefaultsFollowGl) {
  const Scene s = load(R"({"lights": [{}, {}]})");
  EXPECT_TRUE(s.lighting) << "lighting defaults to on when lights are given";
  ASSERT_EQ(s.lights.size(), 2u);
  for (const Light& light : s.lights) {
    EXPECT_EQ(light.position, Vec4(0, 0, 1, 0));
    EXPECT_EQ(light.ambient, Color4(0, 0, 0, 1));
    EXPECT_EQ(light.spot_direction, Vec3(0, 0, -1));
    EXPECT_EQ(light.spot_exponent, 0);
    EXPECT_EQ(light.spot_cutoff, 180);
    EXPECT_EQ(light.constant_attenuation, 1);
    EXPECT_EQ(light.linear_attenuation, 0);
    EXPECT_EQ(light.quadratic_attenuation, 0);
  }
  EXPECT_EQ(s.lights[0].diffuse, Color4(1, 1, 1, 1));
  EXPECT_EQ(s.lights[0].specular, Color4(1, 1, 1, 1));
  EXPECT_EQ(s.lights[1].diffuse, Color4(0, 0, 0, 1));
  EXPECT_EQ(s.lights[1].specular, Color4(0, 0, 0, 1));
}

TEST_F(SceneLoader, LightingFollowsItsKeyOverTheLights) {
  EXPECT_FALSE(load(R"({"lighting": false, "lights": [{}]})").lighting);
  const Scene on = load(R"({"lighting": true})");
  EXPECT_TRUE(on.lighting);
  EXPECT_TRUE(on.lights.empty());
  EXPECT_TRUE(load(R"({"lights": []})").lighting);
}

// ---- parsing ------------------------------------------------------------------

TEST_F(SceneLoader, ParsesTopLevelFields) {
  const Scene s = load(R"({
    "title": "Red parallelogram",
    "description": "EX1.1 \"in\" red",
    "size": [320, 200],
    "pipeline": "phong",
    "shade_model": "flat",
    "background": [0.25, 0.5, 0.75]
  })");
  EXPECT_EQ(s.title, "Red parallelogram");
  EXPECT_EQ(s.description, "EX1.1 \"in\" red");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
  EXPECT_EQ(s.pipeline, Pipeline::Phong);
  EXPECT_EQ(s.shade_model, ex01::ShadeModel::Flat);
  EXPECT_EQ(s.background, Color4(0.25f, 0.5f, 0.75f, 1));
  EXPECT_EQ(load(R"({"pipeline": "gouraud", "lights": [{}]})").pipeline, Pipeline::Gouraud);
  EXPECT_EQ(load(R"({"specular_model": "phong"})").specular_model, ex02::SpecularModel::Phong);
  EXPECT_EQ(load(R"({"background": [1, 0, 0, 0.5]})").background, Color4(1, 0, 0, 0.5f));
}

TEST_F(SceneLoader, ExerciseIsTheParentFolderOutsideScenes) {
  const fs::path path = root_ / "loose" / "my_scene.json";
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "{}";
  const Scene s = loadScene(path);
  EXPECT_EQ(s.name, "my_scene");
  EXPECT_EQ(s.exercise, "loose");
}

TEST_F(SceneLoader, ParsesOrthographicCamera) {
  const Scene s = load(R"({"camera": {"projection": "orthographic", "left": -2, "right": 3,
                           "bottom": -4, "top": 5, "near": 0.5, "far": 7}})");
  EXPECT_EQ(s.camera.projection, Camera::Projection::Orthographic);
  EXPECT_EQ(s.camera.projectionMatrix(), glm::ortho(-2.0f, 3.0f, -4.0f, 5.0f, 0.5f, 7.0f));
  EXPECT_EQ(s.camera.viewMatrix(), Mat4(1));
}

TEST_F(SceneLoader, ParsesPerspectiveCamera) {
  const Scene s = load(R"({"size": [200, 100],
    "camera": {"projection": "perspective", "fovy": 60,
               "eye": [1, 2, 5], "target": [0, 0.5, 0], "up": [0, 1, 0.25]}})");
  const Camera& c = s.camera;
  EXPECT_EQ(c.projection, Camera::Projection::Perspective);
  EXPECT_EQ(c.aspect, 2);
  EXPECT_EQ(c.near, 0.1f) << "perspective default near";
  EXPECT_EQ(c.far, 100) << "perspective default far";
  expectNear(c.projectionMatrix(), glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f));
  EXPECT_EQ(c.viewMatrix(), glm::lookAt(Vec3(1, 2, 5), Vec3(0, 0.5f, 0), Vec3(0, 1, 0.25f)));

  const Scene n = load(R"({"camera": {"projection": "perspective", "near": 2, "far": 9}})");
  EXPECT_EQ(n.camera.near, 2);
  EXPECT_EQ(n.camera.far, 9);
  EXPECT_EQ(n.camera.fovy, 45);
}

TEST_F(SceneLoader, ParsesObject) {
  const Scene s = load(withObject(R"(
    "mesh": {"kind": "triangle"},
    "transform": {"translate": [1, 2, 3], "rotate": [90, 0, 0, 1], "scale": 2},
    "material": {"ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6, 0.7],
                 "specular": [1, 1, 1], "emission": [0, 0.1, 0], "shininess": 32},
    "color": [1, 0, 0],
    "draw": "colored_mesh_3ub")"));
  ASSERT_EQ(s.objects.size(), 1u);
  const Object& o = s.objects[0];
  EXPECT_EQ(o.mesh_description, "triangle");
  EXPECT_EQ(o.mesh.positions, meshes::triangle().positions);
  EXPECT_EQ(o.transform.translate, Vec3(1, 2, 3));
  EXPECT_EQ(o.transform.rotate_degrees, 90);
  EXPECT_EQ(o.transform.rotate_axis, Vec3(0, 0, 1));
  EXPECT_EQ(o.transform.scale, Vec3(2, 2, 2));
  EXPECT_EQ(o.material.ambient, Color4(0.1f, 0.2f, 0.3f, 1));
  EXPECT_EQ(o.material.diffuse, Color4(0.4f, 0.5f, 0.6f, 0.7f));
  EXPECT_EQ(o.material.specular, Color4(1, 1, 1, 1));
  EXPECT_EQ(o.material.emission, Color4(0, 0.1f, 0, 1));
  EXPECT_EQ(o.material.shininess, 32);
  EXPECT_EQ(o.color, Color4(1, 0, 0, 1));
  EXPECT_EQ(o.mesh.colors, std::vector<Color4>(3, Color4(1, 0, 0, 1)))
      << "without colors or colors_ub every vertex gets the object's color";
  EXPECT_EQ(o.draw, GlDraw::ColoredMesh3ub);

  // translate * rotate * scale: (1,0,0) -> (2,0,0) -> (0,2,0) -> (1,4,3).
  const Vec4 p = o.transform.matrix() * Vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1, 1e-6);
  EXPECT_NEAR(p.y, 4, 1e-6);
  EXPECT_NEAR(p.z, 3, 1e-6);

  const Scene v = load(withObject(R"("mesh": {"kind": "quad"}, "transform": {"scale": [1, 2, 3]})"));
  EXPECT_EQ(v.objects.at(0).transform.scale, Vec3(1, 2, 3));
}

TEST_F(SceneLoader, ParsesPerVertexColors) {
  const Scene f = load(withObject(R"("mesh": {"kind": "triangle"}, "color": [0, 0, 0],
                                     "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1, 0.5]])"));
  EXPECT_EQ(f.objects.at(0).mesh.colors, (std::vector<Color4>{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}}));

  const Scene b = load(withObject(R"("mesh": {"kind": "triangle"},
                                     "colors_ub": [[255, 0, 0], [0, 128, 0], [0, 0, 1]])"));
  EXPECT_EQ(b.objects.at(0).mesh.colors,
            (std::vector<Color4>{{1, 0, 0, 1}, {0, 128 / 255.0f, 0, 1}, {0, 0, 1 / 255.0f, 1}}));
}

TEST_F(SceneLoader, BuildsEveryMeshKind) {
  struct Case {
    std::string mesh, description;
    Mesh expected;
  };
  const Case cases[] = {
      {R"({"kind": "parallelogram"})", "parallelogram", meshes::parallelogram()},
      {R"({"kind": "triangle"})", "triangle", meshes::triangle()},
      {R"({"kind": "quad"})", "quad", meshes::quad()},
      {R"({"kind": "polygon", "sides": 5})", "polygon 5", meshes::polygon(5)},
      {R"({"kind": "cube"})", "cube", meshes::cube()},
      {R"({"kind": "sphere"})", "sphere 16x32", meshes::uvSphere(16, 32)},
      {R"({"kind": "sphere", "stacks": 4, "slices": 8})", "sphere 4x8", meshes::uvSphere(4, 8)},
      {R"({"kind": "plane"})", "plane 1x1", meshes::plane(1, 1)},
      {R"({"kind": "plane", "nx": 2, "ny": 3})", "plane 2x3", meshes::plane(2, 3)},
      {R"({"kind": "torus"})", "torus R=1 r=0.25 32x16", meshes::torus(1, 0.25f, 32, 16)},
      {R"({"kind": "torus", "major_radius": 2, "minor_radius": 0.5, "rings": 5, "sides": 4})",
       "torus R=2 r=0.5 5x4", meshes::torus(2, 0.5f, 5, 4)},
  };
  for (const Case& c : cases) {
    const std::string text = withObject("\"mesh\": " + c.mesh);
    const Scene s = load(text);
    ASSERT_EQ(s.objects.size(), 1u) << text;
    const Mesh& mesh = s.objects[0].mesh;
    EXPECT_EQ(s.objects[0].mesh_description, c.description) << text;
    EXPECT_EQ(mesh.primitive, c.expected.primitive) << text;
    EXPECT_EQ(mesh.positions, c.expected.positions) << text;
    EXPECT_EQ(mesh.normals, c.expected.normals) << text;
    EXPECT_EQ(mesh.indices, c.expected.indices) << text;
  }
}

TEST_F(SceneLoader, ParallelogramDrawNeedsNoMesh) {
  const Scene s = load(withObject(R"("draw": "parallelogram", "color": [0, 1, 0])"));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].draw, GlDraw::Parallelogram);
  EXPECT_EQ(s.objects[0].mesh_description, "parallelogram");
  EXPECT_EQ(s.objects[0].mesh.positions, meshes::parallelogram().positions);
  EXPECT_EQ(s.objects[0].color, Color4(0, 1, 0, 1));
}

TEST_F(SceneLoader, LoadsObjRelativeToTheSceneFile) {
  write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "models/tri.obj");
  const Scene s = load(withObject(R"("mesh": {"kind": "obj", "file": "models/tri.obj"},
                                     "color": [0, 0, 1])"));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh_description, "models/tri.obj");
  EXPECT_EQ(s.objects[0].mesh.positions.size(), 3u);
  EXPECT_EQ(s.objects[0].mesh.colors, std::vector<Color4>(3, Color4(0, 0, 1, 1)));
}

TEST_F(SceneLoader, ParsesLightsLightModelAndGrading) {
  const Scene s = load(R"({
    "lights": [{"position": [1, 2, 3, 1], "ambient": [0.1, 0.1, 0.1],
                "diffuse": [0.5, 0.6, 0.7, 0.8], "specular": [0.2, 0.3, 0.4],
                "spot_direction": [0, -1, 0], "spot_exponent": 128, "spot_cutoff": 45,
                "attenuation": [0, 0.5, 0.25]}],
    "light_model": {"ambient": [0, 0, 0], "local_viewer": true, "two_side": true},
    "grading": {"points": 2.5, "tolerance": {"channel_threshold": 3}}
  })");
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.position, Vec4(1, 2, 3, 1));
  EXPECT_EQ(l.ambient, Color4(0.1f, 0.1f, 0.1f, 1));
  EXPECT_EQ(l.diffuse, Color4(0.5f, 0.6f, 0.7f, 0.8f));
  EXPECT_EQ(l.specular, Color4(0.2f, 0.3f, 0.4f, 1));
  EXPECT_EQ(l.spot_direction, Vec3(0, -1, 0));
  EXPECT_EQ(l.spot_exponent, 128);
  EXPECT_EQ(l.spot_cutoff, 45);
  EXPECT_EQ(l.constant_attenuation, 0) << "all-zero-ish attenuation is legal GL";
  EXPECT_EQ(l.linear_attenuation, 0.5f);
  EXPECT_EQ(l.quadratic_attenuation, 0.25f);
  EXPECT_EQ(s.light_model.ambient, Color4(0, 0, 0, 1));
  EXPECT_TRUE(s.light_model.local_viewer);
  EXPECT_TRUE(s.light_model.two_side);
  // "grading" is the grader's to read (tests/grader/tolerance_test.cpp); kept as written.
  ASSERT_TRUE(s.grading.has_value());
  EXPECT_EQ(s.grading->value().at("points"), 2.5);
  EXPECT_EQ(s.grading->path, "grading");
  EXPECT_EQ(s.grading->document->valuePosition(s.grading->pointer), std::make_pair(7, 16));
}

TEST_F(SceneLoader, AcceptsGlRangeEdges) {
  load(withLight(R"("spot_cutoff": 90)"));
  load(withLight(R"("spot_cutoff": 180)"));
  load(withLight(R"("spot_cutoff": 0)"));
  load(withLight(R"("spot_exponent": 0, "attenuation": [0, 0, 0])"));
  load(withObject(R"("mesh": {"kind": "cube"}, "material": {"shininess": 128})"));
  load(withObject(R"("mesh": {"kind": "cube"}, "material": {"diffuse": [2, -1, 0.5]})"))
      /* GL accepts any material color */;
  load(R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}]})");
  EXPECT_EQ(load(withLight(R"("spot_cutoff": 90)")).lights.at(0).spot_cutoff, 90);
  EXPECT_EQ(load(withLight(R"("spot_cutoff": 180)")).lights.at(0).spot_cutoff, 180);
}

// ---- errors ---------------------------------------------------------------------

// ---- fog (exercise 04) ------------------------------------------------------------

TEST_F(SceneLoader, ParsesFogWithGlDefaults) {
  const Scene none = load("{}");
  EXPECT_FALSE(none.fog.has_value()) << "no \"fog\": GL_FOG disabled";
  const Scene defaults = load("{\"fog\": {}}");
  ASSERT_TRUE(defaults.fog.has_value());
  EXPECT_EQ(defaults.fog->mode, ex04::FogMode::Exp);
  EXPECT_EQ(defaults.fog->density, 1.0f);
  EXPECT_EQ(defaults.fog->start, 0.0f);
  EXPECT_EQ(defaults.fog->end, 1.0f);
  EXPECT_EQ(defaults.fog->color, Color4(0, 0, 0, 0));
  const Scene linear =
      load(R"({"fog": {"mode": "linear", "start": 20, "end": 2, "color": [0.5, 0.6, 0.7]}})");
  EXPECT_EQ(linear.fog->mode, ex04::FogMode::Linear);
  EXPECT_EQ(linear.fog->start, 20.0f) << "start beyond end is allowed (fog near the eye)";
  EXPECT_EQ(linear.fog->color, Color4(0.5f, 0.6f, 0.7f, 1));
}

TEST_F(SceneLoader, RejectsBadFog) {
  expectError("{\n  \"fog\": {\"mode\": \"exp3\"}\n}", 2, 19, {"\"exp3\"", "\"exp2\""});
  expectError("{\n  \"fog\": {\"density\": -1}\n}", 2, 22, {"density", "GL_INVALID_VALUE"});
  expectError("{\n  \"fog\": {\"far\": 3}\n}", 2, 11, {"unknown key \"far\""});
  expectError("{\n  \"fog\": [1]\n}", 2, 10, {"\"mode\""});
  expectError("{\n  \"fog\": {\"color\": [1.5, 0, 0]}\n}", 2, 20, {"fog.color", "[0, 1]", "1.5"});
}

TEST_F(SceneLoader, FrameworkDrawIsOneColorAndGouraudNeedsLightsOrFog) {
  const Scene s = load(withObject(R"("mesh": {"kind": "cube"}, "draw": "framework", "color": [1, 0, 0])"));
  EXPECT_EQ(s.objects[0].draw, GlDraw::Framework);
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"triangle\"}, \"draw\": \"framework\",\n"
              "  \"colors\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}]}",
              2, 13, {"\"framework\"", "one \"color\""});
  expectError("{\n  \"pipeline\": \"gouraud\"\n}", 2, 15, {"\"lights\" or \"fog\""});
  EXPECT_TRUE(load(R"({"pipeline": "gouraud", "fog": {}})").fog.has_value());
}

TEST_F(SceneLoader, ColorMaterialNeedsLightingNoTextureAndAKnownMode) {
  const Scene s = load(R"({"objects": [{"mesh": {"kind": "cube"}, "color_material": "diffuse"},
                                        {"mesh": {"kind": "cube"}}], "lights": [{}]})");
  EXPECT_EQ(s.objects[0].color_material, ColorMaterialMode::Diffuse);
  EXPECT_FALSE(s.objects[1].color_material.has_value()) << "absent: None in a scene that uses colour material";
  EXPECT_TRUE(usesColorMaterial(s));
  EXPECT_FALSE(usesColorMaterial(load(R"({"objects": [{"mesh": {"kind": "cube"}}], "lights": [{}]})")));
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"cube\"},\n  \"color_material\": \"diffuse\"}]}", 2, 3,
              {"only matters under lighting", "\"lights\""});
  expectError("{\"lights\": [{}], \"objects\": [{\"mesh\": {\"kind\": \"quad\"},\n"
              "  \"texture\": {\"image\": {\"generator\": \"checkerboard\"}}, \"color_material\": \"ambient\"}]}",
              2, 56, {"cannot be combined with a texture"});
  expectError("{\"lights\": [{}], \"objects\": [{\"mesh\": {\"kind\": \"cube\"},\n  \"color_material\": \"ambient_diffuse\"}]}",
              2, 21, {"ambient_and_diffuse"});
}

TEST_F(SceneLoader, GeneratedTexcoordsNeedWhatTheyAreGeneratedFrom) {
  const std::string faces = R"("camera": {"projection": "perspective"}, )"
                            R"("background_cube_map": [{"generator": "uv_grid", "size": [2, 2]}, )"
                            R"({"generator": "uv_grid", "size": [2, 2]}, {"generator": "uv_grid", "size": [2, 2]}, )"
                            R"({"generator": "uv_grid", "size": [2, 2]}, {"generator": "uv_grid", "size": [2, 2]}, )"
                            R"({"generator": "uv_grid", "size": [2, 2]}])";
  const std::string uv = R"("texture": {"image": {"generator": "uv_grid"}})";
  const Scene s = load("{" + faces + R"(, "objects": [{"mesh": {"kind": "sphere"}, "texcoords": "reflection_map"},
                       {"mesh": {"kind": "cube"}, "texcoords": "sphere_map", )" + uv + "}]}");
  EXPECT_EQ(s.objects[0].texcoords_from, TexcoordSource::ReflectionMap);
  EXPECT_EQ(texGen(s.objects[0]), TexGenMode::ReflectionMap);
  EXPECT_EQ(texGen(s.objects[1]), TexGenMode::SphereMap);
  EXPECT_EQ(s.objects[1].texcoords_from, TexcoordSource::SphereMap);
  const Scene lat_long =
      load(R"({"pipeline": "phong", "objects": [{"mesh": {"kind": "sphere"}, "texcoords": "lat_long", )" + uv + "}]}");
  EXPECT_EQ(lat_long.objects[0].texcoords_from, TexcoordSource::LatLong);
  EXPECT_EQ(texGen(lat_long.objects[0]), TexGenMode::None);
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"texcoords\": \"sphere\"}]}", 2, 16,
              {"now \"lat_long\"", "GL_SPHERE_MAP"});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"texcoords\": \"spherical\"}]}", 2, 16,
              {"lat_long", "sphere_map", "reflection_map"});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"texcoords\": \"sphere_map\"}]}", 2, 16,
              {"samples the object's \"texture\""});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"texcoords\": \"reflection_map\"}]}", 2, 3,
              {"background_cube_map"});
  expectError("{" + faces + ", \"objects\": [{\"mesh\": {\"kind\": \"sphere\"}, " + uv +
                  ",\n  \"texcoords\": \"reflection_map\"}]}",
              1, 372, {"remove the object's \"texture\""});
  expectError("{\"lights\": [{}], \"objects\": [{\"mesh\": {\"kind\": \"sphere\"}, " + uv +
                  ",\n  \"texcoords\": \"sphere_map\"}]}",
              2, 3, {"unlit"});
  expectError("{\"pipeline\": \"gouraud\", \"fog\": {}, " + faces +
                  ", \"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"texcoords\": \"reflection_map\"}]}",
              2, 3, {"gouraud"});
}

// "look" (the materials practical, EX2.18): the framework lights the scene
// itself, so it must be lit, "gl", and hold nothing another function would draw.
TEST_F(SceneLoader, ReadsLooksAndRefusesWhatTheFrameworkCannotLightItself) {
  const std::string lit = R"({"lights": [{}], "objects": [)";
  const Scene s = load(lit + R"({"mesh": {"kind": "sphere"}, "look": "red_plastic"}, {"mesh": {"kind": "cube"}}]})");
  ASSERT_TRUE(s.objects[0].look.has_value());
  EXPECT_EQ(*s.objects[0].look, MaterialLook::RedPlastic);
  EXPECT_FALSE(s.objects[1].look.has_value());
  EXPECT_TRUE(usesLooks(s));
  expectError(lit + "{\"mesh\": {\"kind\": \"sphere\"},\n  \"look\": \"golden\"}]}", 2, 11,
              {"gold", "silver", "red_plastic", "white_plastic", "clay"});
  expectError(lit + "{\"mesh\": {\"kind\": \"sphere\"}, \"look\": \"gold\",\n  \"material\": {}}]}", 2, 15,
              {"lookMaterial (EX2.18)", "remove its \"material\""});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"sphere\"},\n  \"look\": \"gold\"}]}", 2, 3,
              {"lit material", "\"lights\""});
  expectError("{\"pipeline\": \"gouraud\", " + lit.substr(1) +
                  "{\"mesh\": {\"kind\": \"sphere\"},\n  \"look\": \"gold\"}]}",
              2, 3, {"\"pipeline\": \"gl\""});
  expectError(lit + "{\"mesh\": {\"kind\": \"sphere\"}, \"look\": \"gold\"},\n  {\"mesh\": {\"kind\": \"cube\"}, "
                    "\"normals\": \"face\"}]}",
              2, 41, {"mesh normals only"});
  expectError(R"({"lights": [{}], "fog": {},
  "objects": [{"mesh": {"kind": "sphere"}, "look": "clay"}]})", 1, 18, {"grades EX2.18 alone", "\"fog\""});
}

TEST_F(SceneLoader, ReadsPointsLinesAndPolygonModes) {
  const Scene s = load(R"({"objects": [
    {"mesh": {"kind": "vertices", "positions": [[1, 2], [3, 4, 5]]}, "points": {"size": 4}},
    {"mesh": {"kind": "vertices", "positions": [[0, 0], [1, 1], [2, 0]]},
     "lines": {"kind": "loop", "width": 3, "stipple": {"factor": 2, "pattern": "0x0F0F"}}},
    {"mesh": {"kind": "vertices", "positions": [[0, 0], [1, 1]]}, "lines": {"stipple": {"pattern": 255}}},
    {"mesh": {"kind": "sphere"}, "polygon_mode": {"mode": "point", "size": 3}}]})");
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].mesh.positions[1], Vec3(3, 4, 5));
  EXPECT_EQ(s.objects[0].mesh.positions[0].z, 0.0f) << "[x, y] means z = 0";
  EXPECT_EQ(*s.objects[0].point_size, 4.0f);
  const ex01::LineStyle& loop = *s.objects[1].lines;
  EXPECT_EQ(loop.kind, ex01::LineKind::LineLoop);
  EXPECT_EQ(loop.width, 3.0f);
  EXPECT_TRUE(loop.stippled);
  EXPECT_EQ(loop.stipple.factor, 2);
  EXPECT_EQ(loop.stipple.pattern, 0x0F0F);
  EXPECT_EQ(s.objects[2].lines->kind, ex01::LineKind::Lines) << "GL_LINES by default";
  EXPECT_EQ(s.objects[2].lines->stipple.pattern, 255);
  EXPECT_EQ(s.objects[2].lines->stipple.factor, 1);
  EXPECT_EQ(s.objects[3].polygon_mode, ex01::PolygonMode::Point);
  EXPECT_EQ(s.objects[3].polygon_mode_size, 3.0f);
  EXPECT_TRUE(usesPointsOrLines(s));
  EXPECT_FALSE(usesPointsOrLines(load(R"({"objects": [{"mesh": {"kind": "cube"}}]})")));
}

TEST_F(SceneLoader, RefusesPointsAndLinesItCannotDrawOneWay) {
  const std::string two = R"({"kind": "vertices", "positions": [[0, 0], [1, 1]]})";
  const std::string start = "{\"objects\": [{\"mesh\": " + two + ",\n  ";
  expectError(start + "\"points\": {\"size\": 2.5}}]}", 2, 22, {"halfway", "give 2.4 or 2.6"});
  expectError(start + "\"lines\": {\"width\": 0}}]}", 2, 22, {"(0, 255]", "GL_INVALID_VALUE"});
  expectError(start + "\"lines\": {\"width\": 300}}]}", 2, 22, {"(0, 255]"});
  expectError(start + "\"lines\": {\"stipple\": {\"factor\": 0}}}]}", 2, 35, {"[1, 256]"});
  expectError(start + "\"lines\": {\"stipple\": {\"pattern\": \"0x1FFFF\"}}}]}", 2, 36, {"16 bits", "\"0x0F0F\""});
  expectError(start + "\"lines\": {\"kind\": \"strips\"}}]}", 2, 21, {"did you mean \"strip\""});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"vertices\", \"positions\": [[0, 0], [1, 1], [2, 2]]},\n"
              "  \"lines\": {}}]}",
              1, 23, {"3 positions", "even number"});
  expectError("{\"objects\": [\n  {\"mesh\": " + two + "}]}", 2, 12, {"bare \"vertices\"", "\"points\""});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"cube\"},\n  \"points\": {}}]}", 2, 3,
              {"\"vertices\"", "\"polygon_mode\""});
  expectError(start + "\"points\": {}, \"polygon_mode\": {\"mode\": \"line\"}}]}", 2, 17, {"has none"});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"cube\"},\n  \"polygon_mode\": {\"mode\": \"point\", \"width\": 2}}]}",
              2, 37, {"point mode has a \"size\""});
  // The scene around them: unlit, no gouraud, nothing filled, one color.
  expectError("{\"lights\": [{}],\n \"objects\": [{\"mesh\": " + two + ", \"points\": {}}]}", 1, 2,
              {"unlit", "remove its \"lights\""});
  expectError("{\"pipeline\": \"gouraud\", \"objects\": [{\"mesh\": " + two + ",\n  \"points\": {}}]}", 2, 3,
              {"gouraud"});
  expectError("{\"objects\": [{\"mesh\": " + two + ", \"points\": {}},\n  {\"mesh\": {\"kind\": \"cube\"}}]}", 2, 3,
              {"filled mesh", "\"polygon_mode\""});
  expectError(start + "\"points\": {}, \"colors\": [[1, 0, 0], [0, 1, 0]]}]}", 2, 17, {"one \"color\"", "\"colors\""});
}

TEST_F(SceneLoader, RejectsBadJsonSyntax) {
  expectError("{\n  \"title\": \"x\",\n  \"size\": [256, 256],\n}\n", 4, 1, {"invalid JSON", "comma"});
  expectError("{\n  \"title\": \"x\"\n  \"size\": [256, 256]\n}\n", 3, 3, {"invalid JSON"});
  expectError("{\n  \"lighting\": tru\n}", 2, 15, {"invalid JSON", "invalid literal"});
  expectError("{\n  \"size\": [256, 256\n", 2, 20, {"invalid JSON", "end of input"});
  expectError("", 1, 1, {"invalid JSON"});
  expectError("{\"title\": \"x\"} // note", 1, 16, {"invalid JSON", "comments"});
  expectError("{\n  \"points\": 1e999\n}", 2, 13, {"invalid JSON", "1e999"});
}

TEST_F(SceneLoader, RejectsATopLevelThatIsNotAnObject) {
  expectError("\n  [1, 2]", 2, 3, {"one JSON object"});
}

TEST_F(SceneLoader, RejectsDuplicateKeys) {
  expectError("{\n  \"title\": \"a\",\n  \"title\": \"b\"\n}", 3, 3, {"duplicate key \"title\""});
}

TEST_F(SceneLoader, RejectsUnknownTopLevelKeyWithASuggestion) {
  expectError("{\n  \"title\": \"t\",\n  \"lihgts\": [{}]\n}", 3, 3,
              {"unknown key \"lihgts\"", "did you mean \"lights\"?", "\"light_model\""});
  const Failure far = failure("{\"zzzzzz\": 1}");
  EXPECT_EQ(far.message.find("did you mean"), std::string::npos) << far.message;
}

TEST_F(SceneLoader, ReportsTheFirstUnknownKeyInTheText) {
  // nlohmann sorts keys; the error must still point at the earlier one.
  expectError("{\"zeta\": 1,\n \"alpha\": 2}", 1, 2, {"\"zeta\""});
}

TEST_F(SceneLoader, RejectsUnknownLightKey) {
  expectError(R"({
  "lights": [
    {"position": [0, 0, 1, 0],
     "difuse": [1, 1, 1]}
  ]
})",
              4, 6, {"unknown key \"difuse\"", "lights[0]", "did you mean \"diffuse\"?"});
}

TEST_F(SceneLoader, RejectsUnknownPipelineListingTheAcceptedOnes) {
  expectError(R"({"pipeline": "phnog"})", 1, 14,
              {"pipeline", "\"phnog\"", "\"gl\", \"gouraud\", \"phong\"", "did you mean \"phong\"?"});
  expectError(R"({"shade_model": "Flat"})", 1, 17, {"\"smooth\", \"flat\""});
  expectError(withObject(R"("mesh": {"kind": "cube"}, "draw": "mesh")"), 1, 49,
              {"draw", "\"colored_mesh_3f\""});
}

TEST_F(SceneLoader, RejectsShininessOutsideGlRange) {
  expectError(R"({
  "objects": [{
    "mesh": {"kind": "triangle"},
    "material": {
      "shininess": 200
    }
  }]
})",
              5, 20, {"objects[0].material.shininess", "[0, 128]", "GL_INVALID_VALUE", "got 200"});
  expectError(withObject(R"("mesh": {"kind": "cube"}, "material": {"shininess": -1})"), 1, 67,
              {"shininess", "got -1"});
}

TEST_F(SceneLoader, RejectsSpotCutoffOutsideGlRange) {
  // {"lights": [{"spot_cutoff": 91}]}: the value starts at column 29.
  expectError(withLight(R"("spot_cutoff": 91)"), 1, 29,
              {"lights[0].spot_cutoff", "[0, 90], or 180", "GL_INVALID_VALUE", "got 91"});
  expectError(withLight(R"("spot_cutoff": 179)"), 1, 29, {"got 179"});
  expectError(withLight(R"("spot_cutoff": -1)"), 1, 29, {"got -1"});
}

TEST_F(SceneLoader, RejectsSpotExponentOutsideGlRange) {
  expectError(withLight(R"("spot_exponent": 129)"), 1, 31,
              {"lights[0].spot_exponent", "[0, 128]", "got 129"});
}

TEST_F(SceneLoader, RejectsNegativeAttenuation) {
  expectError(R"({"lights": [{"attenuation": [1, -0.5, 0]}]})", 1, 33,
              {"lights[0].attenuation[1]", ">= 0", "got -0.5"});
  expectError(R"({"lights": [{"attenuation": [1, 0]}]})", 1, 29, {"[constant, linear, quadratic]"});
}

TEST_F(SceneLoader, RejectsMoreThanEightLights) {
  std::string text = "{\"lights\": [\n";
  for (int i = 0; i < 9; ++i) text += std::string("  {}") + (i < 8 ? ",\n" : "\n");
  text += "]}";
  expectError(text, 10, 3, {"9", "at most 8", "GL_MAX_LIGHTS"});
}

TEST_F(SceneLoader, RejectsPerVertexColorCountMismatch) {
  expectError(R"({"objects": [{
  "mesh": {"kind": "cube"},
  "colors": [[1, 0, 0], [0, 1, 0]]
}]})",
              3, 13, {"objects[0].colors", "2 colors", "24 vertices", "\"cube\""});
  expectError(withObject(R"("mesh": {"kind": "triangle"}, "colors_ub": [[1, 2, 3]])"), 1, 58,
              {"colors_ub", "has 1 color,", "3 vertices"});
}

TEST_F(SceneLoader, RejectsBadByteColors) {
  // {"objects": [{"mesh": {"kind": "triangle"}, "colors_ub": [[0, 0, 0], [0, 256, 0], ...
  const std::string prefix = R"("mesh": {"kind": "triangle"}, "colors_ub": [[0, 0, 0], )";
  expectError(withObject(prefix + "[0, 256, 0], [0, 0, 0]]"), 1, 74,
              {"objects[0].colors_ub[1][1]", "[0, 255]", "got 256"});
  expectError(withObject(prefix + "[0, 12.5, 0], [0, 0, 0]]"), 1, 74, {"integer", "got 12.5"});
  expectError(withObject(prefix + "[0, 0], [0, 0, 0]]"), 1, 70, {"[r, g, b]"});
  expectError(withObject(R"("mesh": {"kind": "triangle"}, "colors": [[0, 0, 0]],
                           "colors_ub": [[0, 0, 0]])"),
              2, 28, {"both \"colors\" and \"colors_ub\""});
}

TEST_F(SceneLoader, RejectsWrongTypes) {
  expectError(R"({"size": "big"})", 1, 10, {"size", "[width, height]", "got \"big\""});
  expectError(R"({"size": [0, 10]})", 1, 11, {"size[0]", "[1, 4096]", "got 0"});
  expectError(R"({"title": 5})", 1, 11, {"title", "string"});
  expectError(R"({"lighting": "yes"})", 1, 14, {"lighting", "true or false"});
  expectError(R"({"background": [1, 0]})", 1, 16, {"background", "[r, g, b] or [r, g, b, a]"});
  expectError(R"({"background": [1, "0", 0]})", 1, 20, {"background[1]", "must be a number"});
  expectError(R"({"objects": {}})", 1, 13, {"objects", "array"});
  expectError(R"({"camera": [1]})", 1, 12, {"camera", "object"});
  expectError(R"({"lights": [{"position": [0, 0, 1]}]})", 1, 26, {"lights[0].position", "[x, y, z, w]"});
}

TEST_F(SceneLoader, RejectsBadMeshes) {
  expectError(withObject(R"("color": [1, 0, 0])"), 1, 14, {"objects[0]", "needs a \"mesh\""});
  expectError(withObject(R"("mesh": {"sides": 3})"), 1, 23, {"needs a \"kind\"", "\"sphere\""});
  expectError(withObject(R"("mesh": {"kind": "sphre"})"), 1, 32,
              {"\"sphre\"", "did you mean \"sphere\"?", "\"torus\""});
  expectError(withObject(R"("mesh": {"kind": "cube", "stacks": 4})"), 1, 40,
              {"unknown key \"stacks\"", "\"cube\""});
  expectError(withObject(R"("mesh": {"kind": "polygon"})"), 1, 23, {"needs \"sides\""});
  expectError(withObject(R"("mesh": {"kind": "polygon", "sides": 2})"), 1, 52,
              {"objects[0].mesh.sides", "[3, 4096]", "got 2"});
  expectError(withObject(R"("mesh": {"kind": "sphere", "stacks": 1})"), 1, 52, {"stacks", "[2, 4096]"});
  expectError(withObject(R"("mesh": {"kind": "torus", "minor_radius": 2})"), 1, 57,
              {"major_radius", "minor_radius"});
  expectError(withObject(R"("mesh": {"kind": "obj"})"), 1, 23, {"needs \"file\""});
  expectError(withObject(R"("mesh": {"kind": "obj", "file": "nope.obj"})"), 1, 47,
              {"cannot find the OBJ file \"nope.obj\"", "relative to the scene file's folder"});
  expectError(withObject(R"("draw": "parallelogram", "mesh": {"kind": "cube"})"), 1, 48,
              {"\"parallelogram\"", "\"cube\""});
}

TEST_F(SceneLoader, RejectsAnObjThatFailsToLoadAtTheMesh) {
  write("f 1 2 3\n", "broken.obj");  // a face with no vertices
  expectError(withObject(R"("mesh": {"kind": "obj", "file": "broken.obj"})"), 1, 23, {"\"broken.obj\""});
}

TEST_F(SceneLoader, RejectsBadTransforms) {
  expectError(withObject(R"("mesh": {"kind": "cube"}, "transform": {"rotate": [30, 0, 0, 0]})"), 1, 65,
              {"rotate", "axis (0, 0, 0)"});
  expectError(withObject(R"("mesh": {"kind": "cube"}, "transform": {"rotate": [30, 0, 1]})"), 1, 65,
              {"[degrees, axis x, axis y, axis z]"});
  expectError(withObject(R"("mesh": {"kind": "cube"}, "transform": {"scale": "big"})"), 1, 64,
              {"scale", "a number"});
  expectError(withObject(R"("mesh": {"kind": "cube"}, "transform": {"move": [1, 0, 0]})"), 1, 55,
              {"unknown key \"move\"", "\"translate\""});
}

TEST_F(SceneLoader, RejectsBadCameras) {
  expectError(R"({"camera": {"projection": "perspective", "near": 0}})", 1, 50,
              {"camera.near", "> 0", "got 0"});
  expectError(R"({"camera": {"projection": "perspective", "far": 0.05}})", 1, 49,
              {"camera.far", "greater than camera.near"});
  expectError(R"({"camera": {"projection": "perspective", "fovy": 180}})", 1, 50,
              {"camera.fovy", "(0, 180)"});
  expectError(R"({"camera": {"projection": "perspective", "left": -2}})", 1, 42,
              {"camera.left", "orthographic"});
  expectError(R"({"camera": {"fovy": 30}})", 1, 13, {"camera.fovy", "perspective"});
  expectError(R"({"camera": {"left": 1}})", 1, 21, {"camera.left", "camera.right", "differ"});
  expectError(R"({"camera": {"eye": [0, 0, -1]}})", 1, 20, {"camera.eye", "camera.target", "differ"});
  expectError(R"({"camera": {"eye": [0, 0, 5], "up": [0, 0, 2]}})", 1, 37, {"camera.up", "parallel"});
  expectError(R"({"camera": {"projection": "fisheye"}})", 1, 27, {"\"orthographic\", \"perspective\""});
}

// The grading policy's errors are the grader's: tests/grader/tolerance_test.cpp.

TEST_F(SceneLoader, PositionsCountEscapesAndNonAsciiText) {
  // Braces, brackets, quotes and a \u escape inside strings must not confuse the
  // scanner; columns count characters, not bytes ("é" is two bytes).
  const std::string text = "{\"title\": \"a \\\"{[}]\\\" \\u00e9 é\",\n \"pipeline\": \"x\"}";
  expectError(text, 2, 14, {"\"x\""});
  expectError("{\"title\": \"é\", \"pipeline\": \"x\"}", 1, 28, {"\"x\""});
  expectError("\xEF\xBB\xBF{\"pipeline\": \"x\"}", 1, 14, {"\"x\""});  // after a UTF-8 BOM
}

}  // namespace

TEST_F(SceneLoader, GouraudNeedsLights) {
  expectError("{\n  \"pipeline\": \"gouraud\"\n}", 2, 15, {"gouraud", "\"lights\"", "\"phong\""});
}

TEST_F(SceneLoader, TexturesTakeGlDefaultsAndTheGivenImage) {
  const Scene s = load(R"({"objects": [{"mesh": {"kind": "quad"},
      "texture": {"image": {"generator": "checkerboard", "size": [8, 4], "squares": 2}}}]})");
  ASSERT_TRUE(s.objects[0].texture.has_value());
  const TextureSpec& t = *s.objects[0].texture;
  EXPECT_EQ(t.image.width, 8);
  EXPECT_EQ(t.image.height, 4);
  EXPECT_EQ(t.image.rgba.size(), 8u * 4 * 4);
  EXPECT_EQ(t.sampler.mag, Filter::Linear) << "GL's default MAG_FILTER";
  EXPECT_EQ(t.sampler.min, Filter::Nearest) << "GL's default MIN_FILTER is NEAREST_MIPMAP_LINEAR";
  EXPECT_EQ(t.sampler.mip, MipFilter::Linear);
  EXPECT_EQ(t.sampler.wrap_s, WrapMode::Repeat);
  EXPECT_EQ(t.env, EnvMode::Modulate);
  EXPECT_EQ(t.image.rgba[0], 255) << "the checkerboard starts with its first color (white)";
  EXPECT_EQ(t.image.rgba[4 * 4], 0) << "texel (4, 0) is in the second square";
}

TEST_F(SceneLoader, TextureOptionsAndTexcoordTransform) {
  const Scene s = load(R"({"objects": [{"mesh": {"kind": "quad"}, "texcoords": {"scale": [3, 3], "offset": [-1, -1]},
      "texture": {"image": {"generator": "uv_grid"}, "mag": "nearest", "min": "linear_mipmap_nearest",
                  "wrap": ["mirrored_repeat", "clamp_to_border"], "border": [1, 0, 0, 1], "env": "decal",
                  "mipmaps": true, "rescale_to_power_of_two": true}}]})");
  const TextureSpec& t = *s.objects[0].texture;
  EXPECT_EQ(t.sampler.min, Filter::Linear);
  EXPECT_EQ(t.sampler.mip, MipFilter::Nearest);
  EXPECT_EQ(t.sampler.wrap_s, WrapMode::MirroredRepeat);
  EXPECT_EQ(t.sampler.wrap_t, WrapMode::ClampToBorder);
  EXPECT_EQ(t.sampler.border, Color4(1, 0, 0, 1));
  EXPECT_EQ(t.env, EnvMode::Decal);
  EXPECT_TRUE(t.mipmaps && t.rescale_to_power_of_two);
  EXPECT_EQ(s.objects[0].mesh.texcoords[0], Vec2(-1, -1)) << "(0,0) * 3 - 1";
  EXPECT_EQ(s.objects[0].mesh.texcoords[2], Vec2(2, 2)) << "(1,1) * 3 - 1";
}

TEST_F(SceneLoader, TextureErrorsAreLocated) {
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"quad\"},\n  \"texture\": {\"image\": {\"file\": \"missing.png\"}}}]}", 2, 33,
              {"missing.png", "relative path starts at the scene file's folder"});
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"quad\"},\n  \"texture\": {\"image\": {\"generator\": \"plaid\"}}}]}", 2,
              38, {"plaid", "checkerboard"});
  expectError("{\"pipeline\": \"gouraud\", \"lights\": [{}],\n \"objects\": [{\"mesh\": {\"kind\": \"quad\"},\n  \"texture\": "
              "{\"image\": {\"generator\": \"uv_grid\"}}}]}",
              3, 14, {"gouraud pipeline has no texturing"});
  expectError("{\"background_cube_map\": []}", 1, 25, {"6 square images"});
}

TEST_F(SceneLoader, CorruptTextureFileNamesTheFile) {
  std::ofstream(scenes_ / "bad.png") << "this is not a PNG";
  expectError("{\"objects\": [{\"mesh\": {\"kind\": \"quad\"},\n  \"texture\": {\"image\": {\"file\": \"bad.png\"}}}]}", 2, 33,
              {"cannot read the texture image", "bad.png"});
}

// ---- bounded input ----------------------------------------------------------------

TEST_F(SceneLoader, DeepNestingIsRefusedAtTheFirstLevelTooDeep) {
  // 100,000 levels (200 KB): it grew to 16 GiB and ended in std::bad_alloc.
  const std::string deep = "{\"objects\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const fs::path path = write(deep);
  const auto run = testing::runInChild([&] { loadScene(path); });
  ASSERT_TRUE(run.finished && run.threw);
  // The root object is level 1, so the 64th '[' opens level 65, at column 13 + 63.
  EXPECT_EQ(run.message.rfind(path.string() + ":1:76: error: invalid JSON: nesting deeper than 64 levels", 0), 0u)
      << run.message;
  EXPECT_LT(run.peak_rss_mib, 200) << "refusing it cost " << run.peak_rss_mib << " MiB";
}

TEST_F(SceneLoader, NestingUpToTheLimitAndBracketsInStringsPass) {
  // 64 levels: past the nesting check, to the loader's own complaint.
  const Failure at_limit = failure("{\"x\": " + std::string(63, '[') + std::string(63, ']') + "}");
  EXPECT_EQ(at_limit.message.find("nesting"), std::string::npos) << at_limit.message;
  EXPECT_NE(at_limit.message.find("unknown key \"x\""), std::string::npos) << at_limit.message;
  // Brackets inside strings (with an escaped quote before them) are text.
  const Scene s = load("{\"title\": \"\\\"" + std::string(1000, '[') + std::string(1000, '{') + "\"}");
  EXPECT_EQ(s.title.size(), 2001u);
  // A deep value after a string holding a quote: still found, on line 2.
  expectError("{\"title\": \"a \\\" [\",\n \"objects\": " + std::string(70, '[') + "}", 2, 76, {"deeper than 64"});
}

TEST_F(SceneLoader, OversizedSceneFileIsRefusedBeforeParsing) {
  const fs::path path = write("{\"title\": \"" + std::string(5u << 20, 'a') + "\"}");
  try {
    loadScene(path);
    FAIL() << "a 5 MiB scene loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": error: the file is larger than 4 MiB", 0), 0u) << e.what();
  }
  // 4 MiB exactly is read (and then parsed).
  const std::string padding(4u << 20, ' ');
  const Scene s = load("{}" + padding.substr(2));
  EXPECT_EQ(s.objects.size(), 0u);
}

TEST_F(SceneLoader, DevicesAndFifosAreNoSceneFiles) {
  const fs::path fifo = scenes_ / "fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& path : {fifo, fs::path("/dev/zero")}) {
    const auto run = testing::runInChild([&] { loadScene(path); });  // a hang would block the test
    ASSERT_TRUE(run.finished && run.threw) << path;
    EXPECT_EQ(run.message.rfind(path.string() + ": error: not a regular file", 0), 0u) << run.message;
  }
}

TEST_F(SceneLoader, ObjMeshesComeFromTheScenesFolderOnly) {
  const fs::path outside = root_ / "outside";
  fs::create_directories(outside);
  std::ofstream(outside / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const auto obj = [](const std::string& file) {
    return withObject(R"("mesh": {"kind": "obj", "file": ")" + file + R"("})");
  };
  expectError(obj("../../outside/tri.obj"), 1, 47, {"must be inside the scene file's folder", "'..'"});
  expectError(obj((outside / "tri.obj").string()), 1, 47, {"must be inside the scene file's folder"});
  fs::create_symlink(outside / "tri.obj", scenes_ / "link.obj");
  expectError(obj("link.obj"), 1, 23, {"link.obj", "lies outside", "symbolic link"});
  fs::create_symlink("/dev/zero", scenes_ / "zero.obj");
  expectError(obj("zero.obj"), 1, 23, {"zero.obj", "lies outside"});
  ASSERT_EQ(mkfifo((scenes_ / "fifo.obj").c_str(), 0600), 0);
  expectError(obj("fifo.obj"), 1, 23, {"fifo.obj", "not a regular file"});
  // Within the folder, through a subfolder and a link that stays inside: fine.
  write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "models/tri.obj");
  fs::create_symlink("models/tri.obj", scenes_ / "inside.obj");
  EXPECT_EQ(load(obj("inside.obj")).objects.at(0).mesh.positions.size(), 3u);
}

TEST_F(SceneLoader, MeshesAndTexturesHaveASceneWideBudget) {
  // A 70-byte scene asked for a 4096 x 4096 sphere: 1.3 GB and 16 s.
  const std::string huge = withObject(R"("mesh": {"kind": "sphere", "stacks": 4096, "slices": 4096})");
  const fs::path path = write(huge);
  const auto run = testing::runInChild([&] { loadScene(path); });
  ASSERT_TRUE(run.finished && run.threw);
  EXPECT_EQ(run.message.rfind(path.string() + ":1:23: error: objects[0].mesh would bring the scene to 16785409 "
                                              "vertices, more than the 1048576 a scene may have",
                              0),
            0u)
      << run.message;
  EXPECT_LT(run.peak_rss_mib, 200);
  // Each object within the bound, together over it: the third sphere is refused.
  std::string three = "{\"objects\": [";
  for (int i = 0; i < 3; ++i)
    three += std::string(i ? ", " : "") + R"({"mesh": {"kind": "sphere", "stacks": 700, "slices": 700}})";
  expectError(three + "]}", 1, 143, {"objects[2].mesh", "more than the 1048576"});
  // Many small objects add up too (4 MiB holds 100,000 cubes of 24 vertices).
  std::string cubes = "{\"objects\": [";
  for (int i = 0; i < 50000; ++i) cubes += std::string(i ? "," : "") + R"({"mesh": {"kind": "cube"}})";
  EXPECT_NE(failure(cubes + "]}").message.find("objects[43690].mesh would bring the scene to 1048584 vertices"),
            std::string::npos);
  // Textures: one 4096^2 is fine, a second is over.
  const std::string texture = R"({"mesh": {"kind": "quad"}, "texture": {"image": {"generator": "gradient", "size": [4096, 4096]}}})";
  EXPECT_EQ(load("{\"objects\": [" + texture + "]}").objects.size(), 1u);
  expectError("{\"objects\": [" + texture + ",\n" + texture + "]}", 2, 83,
              {"objects[1].texture.image.size would bring the scene to 33554432 texels", "16777216"});
}

TEST_F(SceneLoader, MalformedObjIsReportedWithItsLine) {
  write("v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n", "nan.obj");
  expectError(withObject(R"("mesh": {"kind": "obj", "file": "nan.obj"})"), 1, 23,
              {"cannot make the mesh \"nan.obj\"", "nan.obj:3: error: \"nan\" is not a finite number"});
}

}  // namespace shadelab

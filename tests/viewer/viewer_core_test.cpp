// The viewer's window-free parts: scene settings (--set), the JSON writer (the
// saved scene loads back with loadScene), the camera controls, the heatmap, and
// the source watcher and module builder (a syntax error's message, then a fix).
#include "module_builder.h"
#include "scene_edit.h"
#include "shadelab/scene_writer.h"
#include "view_images.h"

#include "shadelab/grader/catalogue.h"
#include "shadelab/implementation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace shadelab::viewer {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = SHADELAB_SOURCE_ROOT;
const fs::path kBuild = SHADELAB_BUILD_DIR;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("shadelab-viewer-core-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

Scene lectureScene() { return loadScene(kRoot / "exercises/02_lighting/scenes/lecture_example_phong.json"); }

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// ---- --set ----

TEST(ViewerSettings, MaterialShininessSetsEveryObject) {
  Scene s = lectureScene();
  applySetting(s, "material.shininess=5");
  for (const Object& o : s.objects) EXPECT_EQ(o.material.shininess, 5.0f);
}

TEST(ViewerSettings, IndexedFieldsColorsPositionsAndPipeline) {
  Scene s = lectureScene();
  applySetting(s, "objects[0].material.diffuse=1,0,0");
  EXPECT_EQ(s.objects[0].material.diffuse, Color4(1, 0, 0, 1));
  applySetting(s, "lights[0].position=0,0,5,1");
  EXPECT_EQ(s.lights[0].position, Vec4(0, 0, 5, 1));
  applySetting(s, "lights[0].spot_cutoff=20");
  EXPECT_EQ(s.lights[0].spot_cutoff, 20.0f);
  applySetting(s, "lights[0].attenuation=1,0.5,0.25");
  EXPECT_EQ(s.lights[0].linear_attenuation, 0.5f);
  applySetting(s, "pipeline=gouraud");
  EXPECT_EQ(s.pipeline, Pipeline::Gouraud);
  applySetting(s, "specular_model=phong");
  EXPECT_EQ(s.specular_model, ex02::SpecularModel::Phong);
  applySetting(s, "light_model.local_viewer=true");
  EXPECT_TRUE(s.light_model.local_viewer);
  applySetting(s, "size=512,384");
  EXPECT_EQ(s.width, 512);
  EXPECT_FLOAT_EQ(s.camera.aspect, 512.0f / 384.0f);
}

TEST(ViewerSettings, MistakesSayWhatIsAccepted) {
  Scene s = lectureScene();
  const auto message = [&](const std::string& setting) {
    try {
      applySetting(s, setting);
    } catch (const SettingError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_TRUE(contains(message("material.shininess=200"), "[0, 128]")) << message("material.shininess=200");
  EXPECT_TRUE(contains(message("material.shine=2"), "ambient, diffuse, specular, emission or shininess"));
  EXPECT_TRUE(contains(message("lights[3].diffuse=1,1,1"), "the scene has 1")) << message("lights[3].diffuse=1,1,1");
  EXPECT_TRUE(contains(message("objects[0].material.diffuse=1,0"), "[r, g, b]")) << "the scene schema's words";
  EXPECT_TRUE(contains(message("colour=1"), "is not a known key"));
  EXPECT_TRUE(contains(message("shininess"), "key=value"));
  EXPECT_EQ(message("lights[0].position=0,0,1,0"), "(no error)") << "a point light may become directional";
  EXPECT_TRUE(contains(message("lights[0].spot_cutoff=30"), "directional")) << "a directional spotlight is refused";
  EXPECT_EQ(s.objects[0].material.shininess, 100.0f) << "a refused setting changes nothing";

  Scene unlit = loadScene(kRoot / "exercises/01_color/scenes/parallelogram.json");
  try {
    applySetting(unlit, "pipeline=gouraud");
    FAIL() << "gouraud needs lights";
  } catch (const SettingError& e) {
    EXPECT_TRUE(contains(e.what(), "gouraud needs lights")) << e.what();
  }
}

// ---- the saved scene ----

// Every public scene, edited the way the panel edits it, saved to another folder
// and loaded back: the edits are there and everything else is unchanged.
TEST(ViewerSceneWriter, EveryPublicSceneRoundTripsWithEdits) {
  TemporaryDirectory dir;
  int checked = 0;
  for (const auto& entry : grader::discoverScenes(kRoot, false)) {
    SCOPED_TRACE(entry.id());
    const Scene original = loadScene(entry.file);
    Scene edited = original;
    for (Object& o : edited.objects) {
      if (o.look) continue;  // its material is the student's lookMaterial: the scene has none to edit
      o.material.shininess = std::min(128.0f, o.material.shininess + 7.5f);
      o.material.diffuse = Color4(0.1f, 0.7f, 0.3f, 0.9f);
    }
    for (Light& l : edited.lights) {
      l.specular = Color4(0.3f, 0.2f, 0.1f, 1);
      if (l.position.w != 0) {
        l.position += Vec4(0.5f, 0, 0, 0);
        l.spot_exponent = 12;
      }
    }
    orbitCamera(edited.camera, 10, 5);
    const auto allowed = allowedPipelines(edited);
    edited.pipeline = allowed.back();
    const fs::path out = dir.path() / (entry.exercise + "_" + entry.name + ".json");
    // An OBJ mesh must stay beside its scene (the writer refuses to move it):
    // copy it along and save the scene as if it lived there.
    for (const auto& o : edited.objects)
      if (o.mesh_spec.kind == MeshSpec::Kind::Obj) {
        fs::copy_file(entry.file.parent_path() / o.mesh_spec.file, dir.path() / o.mesh_spec.file,
                      fs::copy_options::overwrite_existing);
        edited.file = out;
      }
    saveScene(edited, out);
    Scene back;
    ASSERT_NO_THROW(back = loadScene(out)) << readText(out);
    EXPECT_EQ(back.pipeline, edited.pipeline);
    EXPECT_EQ(back.width, edited.width);
    EXPECT_EQ(back.height, edited.height);
    EXPECT_TRUE(sameCamera(back.camera, edited.camera));
    EXPECT_EQ(back.lighting, edited.lighting);
    ASSERT_EQ(back.objects.size(), edited.objects.size());
    for (std::size_t i = 0; i < back.objects.size(); ++i) {
      if (edited.lighting) {
        EXPECT_EQ(back.objects[i].material.shininess, edited.objects[i].material.shininess);
        EXPECT_EQ(back.objects[i].material.diffuse, edited.objects[i].material.diffuse);
        EXPECT_EQ(back.objects[i].material.ambient, edited.objects[i].material.ambient);
      }
      EXPECT_EQ(back.objects[i].look, edited.objects[i].look);
      EXPECT_EQ(back.objects[i].mesh.positions, original.objects[i].mesh.positions);
      EXPECT_EQ(back.objects[i].mesh.colors, original.objects[i].mesh.colors);
      EXPECT_EQ(back.objects[i].texture.has_value(), original.objects[i].texture.has_value());
      if (back.objects[i].texture) {
        EXPECT_EQ(back.objects[i].texture->image.rgba, original.objects[i].texture->image.rgba);
      }
    }
    ASSERT_EQ(back.lights.size(), edited.lights.size());
    for (std::size_t i = 0; i < back.lights.size(); ++i) {
      const Light &a = back.lights[i], &b = edited.lights[i];
      EXPECT_EQ(a.position, b.position);
      EXPECT_EQ(a.ambient, b.ambient);
      EXPECT_EQ(a.diffuse, b.diffuse);
      EXPECT_EQ(a.specular, b.specular);
      EXPECT_EQ(a.spot_direction, b.spot_direction);
      EXPECT_EQ(a.spot_exponent, b.spot_exponent);
      EXPECT_EQ(a.spot_cutoff, b.spot_cutoff);
      EXPECT_EQ(a.constant_attenuation, b.constant_attenuation);
      EXPECT_EQ(a.linear_attenuation, b.linear_attenuation);
      EXPECT_EQ(a.quadratic_attenuation, b.quadratic_attenuation);
    }
    EXPECT_EQ(back.light_model.ambient, edited.light_model.ambient);
    EXPECT_EQ(back.grading.has_value(), original.grading.has_value());
    if (back.grading) {
      EXPECT_EQ(back.grading->value(), original.grading->value());
    }
    EXPECT_EQ(back.title, original.title);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(ViewerSceneWriter, WritesShortNumbersAndKeepsTheLightKindConsistent) {
  TemporaryDirectory dir;
  Scene s = lectureScene();
  s.objects[0].material.shininess = 12.5f;
  s.lights[0].spot_cutoff = 25;  // the file says "kind": "point"; now it is a spotlight
  const fs::path out = dir.path() / "spot.json";
  saveScene(s, out);
  const std::string text = readText(out);
  EXPECT_TRUE(contains(text, "\"shininess\": 12.5")) << text;
  EXPECT_TRUE(contains(text, "0.2")) << text;
  EXPECT_FALSE(contains(text, "0.200000")) << "floats are written in their shortest form:\n" << text;
  EXPECT_TRUE(contains(text, "\"kind\": \"spot\"")) << text;
  EXPECT_EQ(loadScene(out).lights[0].spot_cutoff, 25.0f);
}

// ---- camera ----

TEST(ViewerCamera, OrbitKeepsTheDistanceToThePivotAndComesBackAfterAFullTurn) {
  Camera c = lectureScene().camera;
  const Camera start = c;
  const float distance = glm::length(c.eye - c.target);
  for (int i = 0; i < 36; ++i) orbitCamera(c, 10, 0);
  EXPECT_NEAR(glm::length(c.eye - c.target), distance, 1e-4f);
  EXPECT_NEAR(glm::length(c.eye - start.eye), 0, 1e-3f);
  orbitCamera(c, 0, 30);
  EXPECT_NEAR(glm::length(c.eye - c.target), distance, 1e-4f);
  EXPECT_NEAR(glm::dot(glm::normalize(c.target - c.eye), c.up), 0, 1e-5f) << "up stays perpendicular";
}

TEST(ViewerCamera, OrthographicIdentityViewOrbitsAboutTheOrigin) {
  Camera c;  // glOrtho(-1,1,-1,1,-1,1), identity view: the pivot is the eye at the origin
  EXPECT_EQ(cameraPivot(c), Vec3(0, 0, 0));
  orbitCamera(c, 90, 0);
  EXPECT_NEAR(glm::length(c.eye), 0, 1e-6f);
  EXPECT_NEAR(glm::length(c.target - c.eye), 1, 1e-5f);
}

TEST(ViewerCamera, PanMovesEyeAndTargetTogetherAndZoomScales) {
  Camera c = lectureScene().camera;
  const Vec3 offset = c.eye - c.target;
  panCamera(c, 10, -5, 256, 256);
  EXPECT_NEAR(glm::length((c.eye - c.target) - offset), 0, 1e-5f);
  EXPECT_LT(c.target.x, 0) << "dragging right moves the camera left";
  zoomCamera(c, 0.5f);
  EXPECT_NEAR(glm::length(c.eye - c.target), 0.5f * glm::length(offset), 1e-4f);

  Camera o;
  zoomCamera(o, 0.5f);
  EXPECT_FLOAT_EQ(o.right - o.left, 1.0f);
}

// ---- heatmap ----

TEST(ViewerHeatmap, ColorsByErrorAgainstTheThreshold) {
  Image expected(3, 1, Color4(0.5f, 0.5f, 0.5f, 1));
  Image actual = expected;
  actual.set(1, 0, Color4(0.5f + 1 / 255.0f, 0.5f, 0.5f, 1));
  actual.set(2, 0, Color4(1, 0.5f, 0.5f, 1));
  const Rgba8 h = errorHeatmap(actual, expected, 1);
  ASSERT_EQ(h.width, 3);
  EXPECT_EQ(h.pixels[0], h.pixels[1]) << "no error: gray";
  EXPECT_LT(h.pixels[0], 64) << "dimmed";
  EXPECT_EQ(h.pixels[4 + 2], 255) << "within the threshold: blue";
  EXPECT_EQ(h.pixels[8 + 0], 255) << "above it: red channel full";
  EXPECT_LT(h.pixels[8 + 1], 255) << "an error of 127 is far toward red";
  EXPECT_EQ(h.pixels[3], 255);
}

TEST(ViewerHeatmap, DisplayedPixelsAreTheGradersEightBitValues) {
  Image image(1, 1, Color4(0.2f, 0.4f, 0.6f, 0.0f));
  const Rgba8 a = toRgba8(image);
  EXPECT_EQ(a.pixels[0], toUnorm8(0.2f));
  EXPECT_EQ(a.pixels[2], toUnorm8(0.6f));
  EXPECT_EQ(a.pixels[3], 255) << "shown opaque";
}

// ---- building ----

TEST(ViewerBuilder, TheConfiguredSourceTreeBuildsWithCMakeAnyOtherDirectly) {
  const BuildSetup here = buildSetupFor(kRoot, kBuild);
  EXPECT_EQ(here.kind, BuildSetup::Kind::CMake);
  EXPECT_EQ(here.module, fs::weakly_canonical(kBuild / "modules/shadelab_exercises.so"));
  TemporaryDirectory dir;
  const BuildSetup copy = buildSetupFor(dir.path(), kBuild);
  EXPECT_EQ(copy.kind, BuildSetup::Kind::Direct);
  EXPECT_FALSE(copy.entry_sources.empty());
  for (const fs::path& entry : copy.entry_sources) EXPECT_TRUE(fs::exists(entry)) << entry;
  EXPECT_FALSE(copy.include_dirs.empty());
}

TEST(ViewerWatcher, ReportsAChangeOnceAfterItHeldStill) {
  TemporaryDirectory dir;
  fs::create_directories(dir.path() / "exercises/01_color");
  const fs::path file = dir.path() / "exercises/01_color/color.cpp";
  std::ofstream(file) << "int a;\n";
  SourceWatcher watcher(dir.path());
  EXPECT_FALSE(watcher.changed());
  std::ofstream(file) << "int a; int b;\n";
  EXPECT_FALSE(watcher.changed()) << "first poll after the change: wait for it to hold still";
  EXPECT_TRUE(watcher.changed());
  EXPECT_FALSE(watcher.changed()) << "reported once";
  std::ofstream(dir.path() / "exercises/01_color/notes.txt") << "not a source\n";
  EXPECT_FALSE(watcher.changed());
  EXPECT_FALSE(watcher.changed());
}

// A copy of the student's exercises whose colour file is the reference
// solution's and whose lighting file has a syntax error.
struct BrokenLightingCopy {
  TemporaryDirectory dir;
  fs::path lighting = dir.path() / "exercises/02_lighting/lighting.cpp";
  std::string good;
  BrokenLightingCopy() {
    fs::copy(kRoot / "exercises", dir.path() / "exercises", fs::copy_options::recursive);
    fs::copy_file(kRoot / "solutions/01_color/color.cpp", dir.path() / "exercises/01_color/color.cpp",
                  fs::copy_options::overwrite_existing);
    good = readText(lighting);
    std::ofstream(lighting) << good << "\nint broken(  // EX-test: a syntax error\n";
  }
};

// The syntax error costs its own exercise only: the module links with exercise
// 02 as stubs, named with the compiler's first error, and exercise 01 runs the
// student's code. Fixed, the next build is complete.
TEST(ViewerBuilder, ASyntaxErrorStubsItsExerciseOnlyAndTheFixBuildsItAll) {
  if (!fs::exists(kRoot / "solutions/01_color/color.cpp")) GTEST_SKIP() << "needs the solutions' sources";
  BrokenLightingCopy copy;
  ModuleBuilder builder(buildSetupFor(copy.dir.path(), kBuild));
  ASSERT_EQ(builder.setup().kind, BuildSetup::Kind::Direct);
  const BuildResult partial = builder.buildNow();
  ASSERT_TRUE(partial.ok) << partial.output;
  EXPECT_FALSE(partial.complete());
  ASSERT_EQ(partial.uncompiled.size(), 1u) << partial.output;
  const UncompiledExercise& broken = partial.uncompiled[0];
  EXPECT_EQ(broken.exercise, "02_lighting");
  EXPECT_EQ(broken.source, "02_lighting/lighting.cpp");
  EXPECT_EQ(broken.first_error.rfind("02_lighting/lighting.cpp:", 0), 0u) << broken.first_error;
  EXPECT_TRUE(contains(broken.first_error, "error:")) << broken.first_error;
  EXPECT_TRUE(contains(partial.output, "02_lighting runs as stubs")) << partial.output;
  EXPECT_EQ(partial.uncompiledExercise("01_color"), nullptr);
  {
    const auto impl = Implementation::load(partial.module);
    EXPECT_EQ(impl->ex01().floatToUnorm8(1.0f), 255) << "exercise 01 is the student's (solution) code";
    try {
      impl->ex02().lambert(Vec3(0, 0, 1), Vec3(0, 0, 1));
      ADD_FAILURE() << "a stubbed function returned";
    } catch (const NotImplemented& e) {
      EXPECT_EQ(e.function(), "EX2.2 lambert") << "named as the exercise's own stub names it";
    }
    EXPECT_THROW(impl->ex02().normalMatrix(Mat4(1.0f)), NotImplemented);
  }

  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a newer mtime than the failed attempt
  std::ofstream(copy.lighting) << copy.good;
  builder.request();  // the background thread, as the viewer uses it
  for (int i = 0; i < 6000 && builder.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto fixed = builder.take();
  ASSERT_TRUE(fixed.has_value());
  EXPECT_TRUE(fixed->complete()) << fixed->output;
  ASSERT_TRUE(fs::exists(fixed->module));
  EXPECT_EQ(fixed->output.find("compiling 01_color"), std::string::npos) << "01's object was kept:\n" << fixed->output;
  {
    const auto impl = Implementation::load(fixed->module);
    EXPECT_THROW(impl->ex02().lambert(Vec3(0, 0, 1), Vec3(0, 0, 1)), NotImplemented) << "the copy's own stub";
    EXPECT_EQ(impl->ex01().floatToUnorm8(1.0f), 255);
  }
  std::error_code ignored;
  fs::remove_all(builder.setup().cache_dir, ignored);
}

// Every source broken, or an exercise with no source: each exercise stubbed.
TEST(ViewerBuilder, AnExerciseWithoutASourceLinksAsStubs) {
  if (!fs::exists(kRoot / "solutions/01_color/color.cpp")) GTEST_SKIP() << "needs the solutions' sources";
  BrokenLightingCopy copy;
  fs::remove(copy.dir.path() / "exercises/03_texture/texture.cpp");
  ModuleBuilder builder(buildSetupFor(copy.dir.path(), kBuild));
  const BuildResult partial = builder.buildNow();
  ASSERT_TRUE(partial.ok) << partial.output;
  ASSERT_NE(partial.uncompiledExercise("03_texture"), nullptr) << partial.output;
  EXPECT_EQ(partial.uncompiledExercise("03_texture")->first_error, "no source file in exercises/03_texture/");
  ASSERT_NE(partial.uncompiledExercise("02_lighting"), nullptr);
  const auto impl = Implementation::load(partial.module);
  EXPECT_THROW(impl->ex03().nearestPowerOfTwo(3), NotImplemented);
  EXPECT_EQ(impl->ex01().floatToUnorm8(0.0f), 0);
  std::error_code ignored;
  fs::remove_all(builder.setup().cache_dir, ignored);
}

// cmake mode: a failed `cmake --build` is redone file by file, so the rest
// still runs; a cmake failure that is no compile error stays a failed build.
// (A build folder that is not one stands in for the failing cmake build: the
// real one cannot be broken under the other tests.)
TEST(ViewerBuilder, AFailedCMakeBuildIsRedoneFileByFile) {
  if (!fs::exists(kRoot / "solutions/01_color/color.cpp")) GTEST_SKIP() << "needs the solutions' sources";
  BrokenLightingCopy copy;
  BuildSetup setup = buildSetupFor(copy.dir.path(), kBuild);
  setup.kind = BuildSetup::Kind::CMake;
  setup.build_dir = copy.dir.path() / "not_a_build";
  setup.module = setup.build_dir / "modules/shadelab_exercises.so";
  const BuildResult partial = ModuleBuilder(setup).buildNow();
  ASSERT_TRUE(partial.ok) << partial.output;
  EXPECT_NE(partial.uncompiledExercise("02_lighting"), nullptr) << partial.output;
  EXPECT_TRUE(contains(partial.output, "built each source on its own")) << partial.output;
  EXPECT_NE(partial.module, setup.module) << "cmake's module is never replaced by a partial one";
  EXPECT_NO_THROW(Implementation::load(partial.module));

  std::ofstream(copy.lighting) << copy.good;
  const BuildResult failed = ModuleBuilder(setup).buildNow();
  EXPECT_FALSE(failed.ok) << failed.output;
  EXPECT_TRUE(contains(failed.output, "the build exited with status")) << failed.output;
  std::error_code ignored;
  fs::remove_all(setup.cache_dir, ignored);
}

}  // namespace
}  // namespace shadelab::viewer

// The Mesa oracle for exercise 01: for every color scene that draws per-vertex
// colored meshes, the solutions' per-pixel (phong) render must match Mesa's own
// rasterization and interpolation of the same scene drawn with glColor/glVertex
// (the gl pipeline) within 1/255 per channel. This keeps the framework's G-buffer
// (coverage, quad split, perspective-correct weights) and the solutions honest
// against an implementation nobody here wrote.
#include "shadelab/implementation.h"
#include "shadelab/render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace shadelab;

namespace {

bool drawsColoredMeshes(const Scene& s) {
  return std::all_of(s.objects.begin(), s.objects.end(),
                     [](const Object& o) { return o.draw != GlDraw::Parallelogram; });
}

// Every exercise-01 scene with a per-pixel twin (the lecture's parallelogram is
// drawn by fixed code, so it has none).
std::vector<fs::path> colorScenes() {
  std::vector<fs::path> files;
  for (const char* tree : {"exercises", "solutions"}) {
    const fs::path dir = fs::path(SHADELAB_SOURCE_ROOT) / tree / "01_color/scenes";
    if (!fs::is_directory(dir)) continue;
    for (const auto& f : fs::directory_iterator(dir))
      if (drawsColoredMeshes(loadScene(f.path()))) files.push_back(f.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const Implementation& solutions() {
  static auto impl = Implementation::load(fs::path(SHADELAB_BUILD_DIR) / "modules/shadelab_solutions.so");
  return *impl;
}

}  // namespace

class Ex01Oracle : public testing::TestWithParam<fs::path> {};

TEST_P(Ex01Oracle, PerPixelMatchesMesaWithinOneLevel) {
  if (!fs::exists(fs::path(SHADELAB_BUILD_DIR) / "modules/shadelab_solutions.so"))
    GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  Scene phong = loadScene(GetParam());
  phong.pipeline = Pipeline::Phong;
  Scene gl = phong;
  gl.pipeline = Pipeline::Gl;
  for (Object& o : gl.objects) o.draw = GlDraw::ColoredMesh3f;

  const RenderResult mine = renderScene(phong, solutions());
  const RenderResult mesa = renderScene(gl, solutions());
  ASSERT_EQ(mine.image.pixels.size(), mesa.image.pixels.size());
  int worst = 0;
  std::size_t worst_at = 0, covered = 0;
  for (std::size_t i = 0; i < mine.image.pixels.size(); ++i) {
    const int d = std::abs(toUnorm8(mine.image.pixels[i]) - toUnorm8(mesa.image.pixels[i]));
    if (d > worst) worst = d, worst_at = i;
    covered += mesa.image.pixels[i] != phong.background[int(i % 4)];
  }
  const std::size_t pixel = worst_at / 4;
  EXPECT_LE(worst, 1) << phong.id() << ": per-pixel and Mesa differ by " << worst << "/255 at (" << pixel % phong.width
                      << ", " << pixel / phong.width << ") channel " << worst_at % 4;
  EXPECT_GT(covered, 100u) << phong.id() << ": the scene must actually draw something";
}

INSTANTIATE_TEST_SUITE_P(AllColorScenes, Ex01Oracle, testing::ValuesIn(colorScenes()),
                         [](const testing::TestParamInfo<fs::path>& p) {
                           const std::string tree = p.param.parent_path().parent_path().parent_path().filename();
                           return p.param.stem().string() + "_" + tree;
                         });

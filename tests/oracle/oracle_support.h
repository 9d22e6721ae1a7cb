// Shared by the oracle tests: load the solutions, list scenes, measure differences.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/envelope.h"
#include "shadelab/image.h"
#include "shadelab/implementation.h"
#include "shadelab/scene.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace oracle {

namespace fs = std::filesystem;

inline fs::path solutionsModule() { return fs::path(SHADELAB_BUILD_DIR) / "modules/shadelab_solutions.so"; }

inline const shadelab::Implementation& solutions() {
  static auto impl = shadelab::Implementation::load(solutionsModule());
  return *impl;
}

// The scene files of one exercise (public and held-out) that `keep` accepts,
// as the grader finds them (shadelab/grader/catalogue.h).
inline std::vector<fs::path> scenesOf(const std::string& exercise,
                                      const std::function<bool(const shadelab::Scene&)>& keep) {
  std::vector<fs::path> files;
  for (const auto& e : shadelab::grader::discoverScenes(SHADELAB_SOURCE_ROOT, /*include_held_out=*/true))
    if (e.exercise == exercise && keep(shadelab::loadScene(e.file))) files.push_back(e.file);
  std::sort(files.begin(), files.end());
  return files;
}

// "name_exercises" / "name_solutions": a readable, unique test name.
inline std::string testName(const fs::path& scene_file) {
  return scene_file.stem().string() + "_" + scene_file.parent_path().parent_path().parent_path().filename().string();
}

struct Difference {
  int max = 0;          // 8-bit steps
  int x = 0, y = 0, channel = 0;
  std::size_t covered = 0;  // pixels that differ from the background in `b`, on the 8-bit grid
};

// The scene's stored acceptance envelope (docs/grading.md, "Envelopes"), or an
// empty image: per pixel, how far its own reference moves when the inputs
// move by a few ulps. Where a scene is stiff, Mesa, which rounds otherwise,
// may land anywhere in it.
inline shadelab::Image envelopeOf(const fs::path& scene_file) {
  for (const auto& e : shadelab::grader::discoverScenes(SHADELAB_SOURCE_ROOT, /*include_held_out=*/true))
    if (e.file == scene_file) return shadelab::grader::loadEnvelope(e);
  return shadelab::Image();
}

// The largest channel difference beyond the envelope's slack (none: exact).
inline Difference difference(const shadelab::Image& a, const shadelab::Image& b, const shadelab::Color4& background,
                             const shadelab::Image& envelope = shadelab::Image()) {
  Difference d;
  const bool has_envelope = envelope.width == a.width && envelope.height == a.height && !envelope.empty();
  for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
    const int slack = has_envelope ? shadelab::toUnorm8(envelope.pixels[i - i % 4]) : 0;
    const int e = std::max(0, std::abs(shadelab::toUnorm8(a.pixels[i]) - shadelab::toUnorm8(b.pixels[i])) - slack);
    if (e > d.max) {
      d.max = e;
      d.x = static_cast<int>((i / 4) % a.width);
      d.y = static_cast<int>((i / 4) / a.width);
      d.channel = static_cast<int>(i % 4);
    }
    if (i % 4 == 0) {
      // On the grid the framebuffer stores: a gl render's background is the
      // clear color rounded to 8 bits, which a float comparison never matches.
      const float* p = &b.pixels[i];
      bool drawn = false;
      for (int c = 0; c < 3; ++c) drawn |= shadelab::toUnorm8(p[c]) != shadelab::toUnorm8(background[c]);
      d.covered += drawn;
    }
  }
  return d;
}

}  // namespace oracle

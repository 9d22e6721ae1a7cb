// Error against render time: one scene rendered over sphere tessellations,
// the gouraud and phong pipelines and supersampling factors, each compared with
// a high-quality render of the same scene (finest sphere, phong, 4x4
// supersampled) by the same implementation. `shadelab sweep SCENE`.
#pragma once

#include "shadelab/grader/worker.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::grader {

struct SweepOptions {
  WorkerOptions workers;
  std::vector<int> stacks = {4, 8, 16, 32, 64};  // sphere stacks; slices = 2 x stacks
  std::vector<int> supersampling = {1, 2, 4};
  int reference_stacks = 128, reference_supersampling = 4;
};

struct SweepPoint {
  Pipeline pipeline = Pipeline::Gouraud;
  int stacks = 0, supersampling = 1;
  double milliseconds = 0;
  double rmse = 0, max_error = 0, psnr = 0;  // against the high-quality render, 8-bit steps
  std::string failure;                       // why it did not render, if it did not
  bool best_so_far = false;                  // less error than every faster configuration (the Pareto front)
};

struct SweepResult {
  std::string scene;
  double reference_milliseconds = 0;
  std::vector<SweepPoint> points;  // fastest first
};

// Throws SceneError when the scene has no uv sphere to re-tessellate or is not lit.
SweepResult sweep(const Scene& scene, const SweepOptions& options);

void printSweep(const SweepResult& result, std::ostream& out);
// DIR/sweep.csv, DIR/sweep.json and DIR/sweep.svg (error against time), atomic.
void writeSweep(const SweepResult& result, const std::filesystem::path& dir);

// `k` x `k` pixel boxes averaged, then rounded to 8 bits as a display would.
Image downsample(const Image& image, int k);

}  // namespace shadelab::grader

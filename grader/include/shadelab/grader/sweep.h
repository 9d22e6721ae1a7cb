// Error against render time, for any scene: `shadelab sweep SCENE`. The scene is
// rendered in every combination of the parameters that trade quality for time
// in its kind of scene (tessellation, supersampling, pipeline, texture filters,
// ...; grader/src/sweep/parameters.cpp lists them), each combination timed
// over several rounds interleaved with the others, and each compared with a
// converged render (every parameter at its best value) and with the scene's
// reference. docs/error-vs-time.md says how to read it.
#pragma once

#include "shadelab/grader/timing.h"
#include "shadelab/grader/tolerance.h"
#include "shadelab/grader/worker.h"
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::grader {

// Parameter name and value pairs, in the sweep's parameter order.
using SweepSettings = std::vector<std::pair<std::string, std::string>>;

// A parameter and the values it takes, as written on the command line
// (--param tessellation=0.5,1,2).
struct SweepParameter {
  std::string name;
  std::vector<std::string> values;
};

struct SweepOptions {
  WorkerOptions workers;
  // Replace a default parameter's values, or add a parameter the scene's kind
  // does not sweep by default. A parameter given with a single value is held
  // there (and is no longer one of the sweep's axes).
  std::vector<SweepParameter> parameters;
  int repeats = 5;                 // renders per configuration, one per round
  std::uint64_t seed = 1;          // the order of the configurations within each round
  Tolerance tolerance;             // the scene's: failing shares are counted with it
  Image reference, envelope;       // the scene's stored reference and envelope; empty: none
};

// One configuration's render against one image, on the scene's pixel grid.
struct SweepError {
  double rmse = 0, max_error = 0;  // 8-bit steps
  double failing_share = 0;        // pixels above the scene's threshold (after its position tolerance)
  double delta_e_mean = 0, delta_e_p95 = 0;  // CIEDE2000 (colour_difference.h)
  bool passes = false;             // the scene's whole tolerance would accept it
};

struct SweepPoint {
  SweepSettings settings;  // in the result's parameter order
  std::string label;                                          // "pipeline=phong tessellation=2 supersampling=4"
  Interval wall_ms, cpu_ms;       // the render (shading, drawing, read-back); CPU of every thread
  std::vector<double> wall_samples;
  SweepError converged;                    // against the converged render
  std::optional<SweepError> reference;     // against the scene's reference, where there is one
  std::string failure;                     // why it did not render, if it did not
  bool frontier = false;      // less error than every configuration with a lower median time
  bool within_noise = false;  // off the frontier, but its time range overlaps every frontier point that beats it
};

struct SweepMachine {
  std::string cpu, renderer, gl_version;
  unsigned cores = 0;
  double load_before = 0, load_after = 0;  // 1-minute load average
};

struct SweepResult {
  std::string scene, kind;  // kind: "colour", "lighting" or "texture"
  std::vector<SweepParameter> parameters;  // the axes, in the order of each point's settings
  SweepSettings held;       // parameters given one value
  SweepSettings converged;  // the converged render's settings
  double converged_ms = 0;
  bool has_reference = false;
  int repeats = 0;
  SweepMachine machine;
  std::vector<SweepPoint> points;  // by median wall time, fastest first; failures last
};

// Throws SceneError for a parameter the scene cannot take (a texture filter
// on a scene without a texture, a value out of range), naming what it can.
SweepResult sweep(const Scene& scene, const SweepOptions& options);

// "pipeline=phong supersampling=4", or "the scene as it is" for none: labels and headers.
std::string settingsText(const SweepSettings& settings);

// The parameters and default values `shadelab sweep --help` lists.
std::string describeSweepParameters();

void printSweep(const SweepResult& result, std::ostream& out);
// DIR/sweep.csv, DIR/sweep.json, DIR/index.html (the chart and the table) and
// DIR/chart.min.js (Chart.js, from Debian's libjs-chart.js), each atomic.
void writeSweep(const SweepResult& result, const std::filesystem::path& dir);

// `k` x `k` pixel boxes averaged, then rounded to 8 bits as a display would.
Image downsample(const Image& image, int k);
// Each pixel repeated to `width` x `height` (nearest), as a display scales up.
Image upscaleNearest(const Image& image, int width, int height);

}  // namespace shadelab::grader

// The sweep's run: configurations from the knobs (parameters.h), rounds of
// renders in one engine, and each configuration's timings and errors.
#include "shadelab/grader/sweep.h"

#include "shadelab/grader/colour_difference.h"
#include "shadelab/grader/compare.h"
#include "shadelab/grader/timing.h"
#include "sweep/parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace shadelab::grader {

using sweeps::Settings;

namespace {

// The axes: the scene kind's defaults, then the command line's replacements and
// additions, each value tried on the scene so that a bad one is refused up front.
void chooseAxes(const Scene& scene, const SweepOptions& options, SweepResult& result) {
  std::vector<SweepParameter> axes;
  for (const auto& knob : sweeps::knobs())
    if (knob.applies(scene))
      if (auto values = knob.defaults(scene); !values.empty()) axes.push_back({knob.name, values});
  for (const auto& p : options.parameters) {
    const sweeps::Knob* knob = sweeps::findKnob(p.name);
    if (!knob) throw SceneError(scene.file, 0, 0, "sweep has no parameter \"" + p.name + "\"; it has:\n" + describeSweepParameters());
    if (!knob->applies(scene))
      throw SceneError(scene.file, 0, 0, "the parameter " + p.name + " does not apply to this scene (" + knob->about + ")");
    if (p.values.empty()) throw SceneError(scene.file, 0, 0, "--param " + p.name + "= names no value");
    for (const auto& v : p.values) {
      Scene trial = scene;
      try {
        knob->apply(trial, v);
      } catch (const std::invalid_argument& e) {
        throw SceneError(scene.file, 0, 0, e.what());
      }
    }
    axes.erase(std::remove_if(axes.begin(), axes.end(), [&](const auto& a) { return a.name == p.name; }), axes.end());
    if (p.values.size() == 1) {
      result.held.emplace_back(p.name, p.values[0]);
    } else {
      axes.push_back(p);
    }
  }
  if (axes.empty())
    throw SceneError(scene.file, 0, 0, "nothing to sweep: give a parameter two or more values, e.g. --param supersampling=1,2,4");
  result.parameters = axes;
  result.converged = result.held;
  for (const auto& a : axes) result.converged.emplace_back(a.name, sweeps::findKnob(a.name)->best(scene, a.values));
}

std::vector<Settings> combinations(const SweepResult& result) {
  std::vector<Settings> all = {{}};
  for (const auto& axis : result.parameters) {
    std::vector<Settings> next;
    for (const auto& partial : all)
      for (const auto& v : axis.values) {
        Settings s = partial;
        s.emplace_back(axis.name, v);
        next.push_back(s);
      }
    all = std::move(next);
  }
  return all;
}

// A render of a configured scene back on the scene's own pixel grid.
Image onSceneGrid(const Image& image, const Settings& settings, const Scene& scene) {
  Image out = downsample(image, sweeps::supersamplingOf(settings));
  if (out.width != scene.width || out.height != scene.height) out = upscaleNearest(out, scene.width, scene.height);
  return out;
}

SweepError errorAgainst(const Image& image, const Image& expected, const Tolerance& tolerance,
                        const Image& envelope = Image()) {
  SweepError e;
  const Comparison c = compareImages(image, expected, tolerance, envelope);
  if (!c.same_size) throw std::runtime_error("the render and the image it is compared with differ in size");
  e.rmse = c.rmse;
  e.max_error = c.max_error;
  e.failing_share = c.failing_fraction;
  e.passes = c.passed;
  const ColourDifference d = colourDifference(image, expected);
  e.delta_e_mean = d.mean;
  e.delta_e_p95 = d.p95;
  return e;
}

void markFrontier(std::vector<SweepPoint>& points) {
  std::stable_sort(points.begin(), points.end(), [](const SweepPoint& a, const SweepPoint& b) {
    if (a.failure.empty() != b.failure.empty()) return a.failure.empty();
    return a.wall_ms.median < b.wall_ms.median;
  });
  double best = std::numeric_limits<double>::infinity();
  for (auto& p : points)
    if (p.failure.empty() && p.converged.rmse < best) best = p.converged.rmse, p.frontier = true;
  for (auto& p : points) {
    if (!p.failure.empty() || p.frontier) continue;
    bool overlaps_all = true;
    for (const auto& f : points)
      if (f.frontier && f.wall_ms.median <= p.wall_ms.median && f.converged.rmse <= p.converged.rmse)
        overlaps_all = overlaps_all && f.wall_ms.max >= p.wall_ms.min;
    p.within_noise = overlaps_all;
  }
}

}  // namespace

Image downsample(const Image& image, int k) {
  if (k == 1) return image;
  Image out(image.width / k, image.height / k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      float sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx) {
          const float* p = image.at(x * k + dx, y * k + dy);
          for (int ch = 0; ch < 4; ++ch) sum[ch] += p[ch];
        }
      float* o = out.at(x, y);
      for (int ch = 0; ch < 4; ++ch) o[ch] = sum[ch] / float(k * k);
    }
  quantizeToUnorm8(out);
  return out;
}

Image upscaleNearest(const Image& image, int width, int height) {
  Image out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int sx = std::min(image.width - 1, int(std::int64_t(x) * image.width / width));
      const int sy = std::min(image.height - 1, int(std::int64_t(y) * image.height / height));
      const float* p = image.at(sx, sy);
      float* o = out.at(x, y);
      std::copy(p, p + 4, o);
    }
  return out;
}

std::string settingsText(const SweepSettings& settings) {
  std::string text;
  for (const auto& [name, value] : settings) text += (text.empty() ? "" : " ") + name + "=" + value;
  return text.empty() ? "the scene as it is" : text;
}

std::string describeSweepParameters() {
  std::ostringstream out;
  for (const auto& k : sweeps::knobs()) out << "  " << k.name << ": " << k.about << "\n";
  out << "Defaults: a colour scene sweeps size and supersampling; a lit one pipeline, tessellation (where a\n"
         "mesh is generated) and supersampling; a textured one min_filter, supersampling and rescale (where\n"
         "the scene rescales).\n";
  return out.str();
}

SweepResult sweep(const Scene& scene, const SweepOptions& options) {
  if (options.repeats < 1) throw std::invalid_argument("--repeats must be at least 1");
  SweepResult result;
  result.scene = scene.id();
  result.kind = sweeps::sceneKind(scene);
  result.repeats = options.repeats;
  result.has_reference = !options.reference.empty();
  chooseAxes(scene, options, result);

  const std::vector<Settings> configurations = combinations(result);
  std::vector<SweepPoint> points(configurations.size());
  std::vector<Scene> scenes(configurations.size());
  std::vector<std::size_t> renderable;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    SweepPoint& p = points[i];
    p.settings = configurations[i];
    p.label = settingsText(p.settings);
    Settings all = result.held;
    all.insert(all.end(), p.settings.begin(), p.settings.end());
    try {
      scenes[i] = sweeps::configured(scene, all);
      renderable.push_back(i);
    } catch (const std::exception& e) {
      p.failure = std::string("cannot be made: ") + e.what();
    }
  }
  const Scene converged_scene = sweeps::configured(scene, result.converged);

  WorkerOptions workers = options.workers;
  workers.jobs = 1;        // one render at a time: the times are compared with each other
  workers.shuffle_seed = 0;  // the order is chosen here
  result.machine.cpu = cpuModel();
  result.machine.cores = cpuCores();
  result.machine.load_before = loadAverage();

  Image converged;
  std::vector<Image> images(points.size());
  std::vector<std::vector<double>> cpu(points.size());
  std::mt19937_64 random(options.seed);
  for (int round = 0; round < options.repeats; ++round) {
    // Interleaved: every configuration once per round, in an order of its own,
    // so that a burst of load spreads over all of them instead of one.
    std::vector<std::size_t> order = renderable;
    std::shuffle(order.begin(), order.end(), random);
    std::vector<const Scene*> batch;
    if (round == 0) batch.push_back(&converged_scene);
    for (std::size_t i : order) batch.push_back(&scenes[i]);
    const auto rendered = renderInWorkers(batch, workers);
    std::size_t at = 0;
    if (round == 0) {
      const WorkerResult& r = rendered[at++];
      if (r.outcome != Outcome::Rendered)
        throw std::runtime_error("the converged render failed (" + std::string(toString(r.outcome)) + "): " + r.message);
      converged = onSceneGrid(r.render.image, result.converged, scene);
      result.converged_ms = r.render.milliseconds;
      result.machine.renderer = r.render.gl.renderer;
      result.machine.gl_version = r.render.gl.version;
    }
    for (std::size_t i : order) {
      const WorkerResult& r = rendered[at++];
      SweepPoint& p = points[i];
      if (r.outcome != Outcome::Rendered) {
        if (p.failure.empty()) p.failure = std::string(toString(r.outcome)) + ": " + r.message;
        continue;
      }
      p.wall_samples.push_back(r.render.milliseconds);
      cpu[i].push_back(r.render.cpu_milliseconds);
      if (images[i].empty()) images[i] = onSceneGrid(r.render.image, p.settings, scene);
    }
  }
  result.machine.load_after = loadAverage();

  for (std::size_t i = 0; i < points.size(); ++i) {
    SweepPoint& p = points[i];
    if (!p.failure.empty()) continue;
    p.wall_ms = intervalOf(p.wall_samples);
    p.cpu_ms = intervalOf(cpu[i]);
    p.converged = errorAgainst(images[i], converged, options.tolerance);
    if (result.has_reference && options.reference.width == scene.width && options.reference.height == scene.height)
      p.reference = errorAgainst(images[i], options.reference, options.tolerance, options.envelope);
  }
  markFrontier(points);
  result.points = std::move(points);
  return result;
}

}  // namespace shadelab::grader

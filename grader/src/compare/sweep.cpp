#include "shadelab/grader/sweep.h"

#include "shadelab/atomic_file.h"
#include "shadelab/grader/compare.h"
#include "shadelab/meshes.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace shadelab::grader {

namespace {

const char* pipelineName(Pipeline p) { return p == Pipeline::Gl ? "gl" : p == Pipeline::Phong ? "phong" : "gouraud"; }

bool isSphere(const Object& o) { return o.mesh_description.rfind("sphere", 0) == 0; }

Scene variant(const Scene& scene, Pipeline pipeline, int stacks, int supersampling) {
  Scene v = scene;
  v.pipeline = pipeline;
  v.width = scene.width * supersampling;
  v.height = scene.height * supersampling;
  for (Object& o : v.objects)
    if (isSphere(o)) {
      o.mesh = meshes::uvSphere(stacks, 2 * stacks);
      o.mesh_description = "sphere " + std::to_string(stacks) + "x" + std::to_string(2 * stacks);
    }
  return v;
}

std::string fixed(double v, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string label(const SweepPoint& p) {
  return std::string(pipelineName(p.pipeline)) + " " + std::to_string(p.stacks) + "x" + std::to_string(2 * p.stacks) +
         " ss" + std::to_string(p.supersampling);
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

SweepResult sweep(const Scene& scene, const SweepOptions& options) {
  if (!scene.lighting || std::none_of(scene.objects.begin(), scene.objects.end(), isSphere))
    throw SceneError(scene.file, 0, 0,
                     "sweep needs a lit scene with a \"sphere\" mesh to tessellate (e.g. 02_lighting/coarse_highlight_gouraud)");
  std::vector<Scene> scenes = {
      variant(scene, Pipeline::Phong, options.reference_stacks, options.reference_supersampling)};
  std::vector<SweepPoint> points;
  for (Pipeline pipeline : {Pipeline::Gouraud, Pipeline::Phong})
    for (int stacks : options.stacks)
      for (int k : options.supersampling) {
        scenes.push_back(variant(scene, pipeline, stacks, k));
        SweepPoint point;
        point.pipeline = pipeline, point.stacks = stacks, point.supersampling = k;
        points.push_back(point);
      }
  std::vector<const Scene*> pointers;
  for (const auto& s : scenes) pointers.push_back(&s);
  WorkerOptions workers = options.workers;
  workers.jobs = 1;  // one at a time: the times are compared with each other
  const auto rendered = renderInWorkers(pointers, workers);
  if (rendered[0].outcome != Outcome::Rendered)
    throw std::runtime_error("the high-quality render failed: " + rendered[0].message);
  const Image reference = downsample(rendered[0].render.image, options.reference_supersampling);

  SweepResult result;
  result.scene = scene.id();
  result.reference_milliseconds = rendered[0].render.milliseconds;
  Tolerance exact;
  exact.position_tolerance = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const WorkerResult& r = rendered[i + 1];
    SweepPoint& p = points[i];
    if (r.outcome != Outcome::Rendered) {
      p.failure = std::string(toString(r.outcome)) + ": " + r.message;
      continue;
    }
    const Comparison c = compareImages(downsample(r.render.image, p.supersampling), reference, exact);
    p.milliseconds = r.render.milliseconds;
    p.rmse = c.rmse;
    p.max_error = c.max_error;
    p.psnr = c.psnr;
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const auto& a, const auto& b) { return a.milliseconds < b.milliseconds; });
  double best = std::numeric_limits<double>::infinity();
  for (auto& p : points)
    if (p.failure.empty() && p.rmse < best) best = p.rmse, p.best_so_far = true;
  result.points = std::move(points);
  return result;
}

void printSweep(const SweepResult& result, std::ostream& out) {
  out << "sweep of " << result.scene << " against phong, finest sphere, 4x4 supersampled ("
      << fixed(result.reference_milliseconds, 1) << " ms)\n"
      << "configuration             render ms   RMSE/255  max err   PSNR dB\n"
      << "(* = less error than every faster configuration)\n";
  for (const auto& p : result.points) {
    std::string name = label(p);
    name.resize(std::max<std::size_t>(name.size(), 24), ' ');
    if (!p.failure.empty()) {
      out << name << "  " << p.failure << "\n";
      continue;
    }
    char line[160];
    std::snprintf(line, sizeof line, "%s  %9.1f  %9.3f  %7.0f  %8s %s\n", name.c_str(), p.milliseconds, p.rmse,
                  p.max_error, std::isinf(p.psnr) ? "inf" : fixed(p.psnr, 1).c_str(), p.best_so_far ? "*" : "");
    out << line;
  }
}

void writeSweep(const SweepResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "pipeline,stacks,slices,supersampling,render_ms,rmse,max_error,psnr\n";
  nlohmann::json points = nlohmann::json::array();
  double max_ms = 1, max_rmse = 0.01;
  for (const auto& p : result.points) {
    if (!p.failure.empty()) continue;
    csv << pipelineName(p.pipeline) << "," << p.stacks << "," << 2 * p.stacks << "," << p.supersampling << ","
        << p.milliseconds << "," << p.rmse << "," << p.max_error << "," << (std::isinf(p.psnr) ? 0 : p.psnr) << "\n";
    points.push_back({{"pipeline", pipelineName(p.pipeline)}, {"stacks", p.stacks}, {"supersampling", p.supersampling},
                      {"render_ms", p.milliseconds}, {"rmse", p.rmse}, {"max_error", p.max_error},
                      {"best_so_far", p.best_so_far}});
    max_ms = std::max(max_ms, p.milliseconds);
    max_rmse = std::max(max_rmse, p.rmse);
  }
  writeFileAtomically(dir / "sweep.csv", csv.str());
  writeFileAtomically(dir / "sweep.json",
                      nlohmann::json{{"scene", result.scene}, {"reference_ms", result.reference_milliseconds},
                                     {"points", points}}.dump(2) + "\n");

  // RMSE (log scale) against time (log scale): gouraud red, phong blue; the
  // dot's size grows with the supersampling factor.
  const int w = 720, h = 420, left = 64, bottom = 44, top = 24, right = 20;
  const double lo_ms = 1, lo_rmse = 0.01;
  const auto x = [&](double ms) { return left + (w - left - right) * std::log10(std::max(ms, lo_ms) / lo_ms) / std::log10(max_ms / lo_ms * 1.2); };
  const auto y = [&](double rmse) {
    return h - bottom - (h - bottom - top) * std::log10(std::max(rmse, lo_rmse) / lo_rmse) / std::log10(max_rmse / lo_rmse * 1.2);
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"11\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"16\" font-size=\"13\">" << result.scene
      << ": error against render time (log-log)</text>\n"
      << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - right << "\" y2=\"" << h - bottom
      << "\" stroke=\"#888\"/><line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << h - bottom
      << "\" stroke=\"#888\"/>\n";
  for (double ms = 1; ms <= max_ms * 1.2; ms *= 10)
    svg << "<text x=\"" << x(ms) << "\" y=\"" << h - bottom + 16 << "\" text-anchor=\"middle\">" << ms << "</text>\n";
  for (double r = lo_rmse; r <= max_rmse * 1.2; r *= 10)
    svg << "<text x=\"" << left - 6 << "\" y=\"" << y(r) + 4 << "\" text-anchor=\"end\">" << r << "</text>\n";
  svg << "<text x=\"" << (left + w) / 2 << "\" y=\"" << h - 8 << "\" text-anchor=\"middle\">render time (ms)</text>"
      << "<text transform=\"translate(14," << (top + h - bottom) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">RMSE against the high-quality render (8-bit steps)</text>\n";
  for (const auto& p : result.points) {
    if (!p.failure.empty()) continue;
    svg << "<circle cx=\"" << x(p.milliseconds) << "\" cy=\"" << y(p.rmse) << "\" r=\"" << 2 + 2 * p.supersampling
        << "\" fill=\"" << (p.pipeline == Pipeline::Phong ? "#0969da" : "#cf222e") << "\" fill-opacity=\"0.6\"><title>"
        << label(p) << "</title></circle>\n";
  }
  svg << "<text x=\"" << w - right - 150 << "\" y=\"" << top + 14 << "\" fill=\"#cf222e\">gouraud</text><text x=\""
      << w - right - 80 << "\" y=\"" << top + 14 << "\" fill=\"#0969da\">phong</text></svg>\n";
  writeFileAtomically(dir / "sweep.svg", svg.str());
}

}  // namespace shadelab::grader

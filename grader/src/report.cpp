#include "shadelab/grader/report.h"

#include "shadelab/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab::grader {

namespace {
std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

nlohmann::json colorJson(const Color4& c) { return {c.r, c.g, c.b, c.a}; }

// JSON has no infinity: an exact match's PSNR is written as null.
nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json comparisonJson(const Comparison& c) {
  nlohmann::json worst = nlohmann::json::array();
  for (const auto& p : c.worst)
    worst.push_back({{"x", p.x}, {"y", p.y}, {"error", p.error}, {"in_place_error", p.raw_error},
                     {"actual", colorJson(p.actual)}, {"expected", colorJson(p.expected)}});
  return {{"verdict", toString(c.verdict)}, {"passed", c.passed}, {"credit", c.credit}, {"reason", c.reason},
          {"same_size", c.same_size}, {"max_error", c.max_error}, {"mean_error", c.mean_error}, {"rmse", c.rmse},
          {"psnr", finite(c.psnr)}, {"matched_max_error", c.matched_max_error}, {"matched_rmse", c.matched_rmse},
          {"failing_pixels", c.failing_pixels}, {"failing_fraction", c.failing_fraction},
          {"unmatched_in_place", c.unmatched_in_place}, {"constant_image_fraction", c.constant_image_fraction},
          {"zero_credit_at", c.zero_credit_at}, {"worst_pixels", worst}};
}

nlohmann::json toleranceJson(const Tolerance& t) {
  return {{"channel_threshold", t.channel_threshold}, {"position_tolerance", t.position_tolerance},
          {"max_failing_fraction", t.max_failing_fraction}, {"max_rmse", t.max_rmse},
          {"zero_credit_fraction", t.zero_credit_fraction}, {"why", t.why}};
}

void printTable(const GradeRun& run, std::ostream& out) {
  std::size_t id_width = 5;
  for (const auto& s : run.scenes) id_width = std::max(id_width, s.entry.id().size());
  out << pad("scene", id_width) << "  " << pad("status", 16) << pad("points", 12) << pad("max err", 9)
      << pad("failing", 10) << "render ms\n";
  for (const auto& s : run.scenes) {
    const bool compared = s.status == Status::Pass || s.status == Status::Warn || s.status == Status::Fail;
    out << pad(s.entry.id(), id_width) << "  " << pad(toString(s.status), 16)
        << pad(fixed(s.points, 1) + "/" + fixed(s.max_points, 1), 12)
        << pad(compared ? std::to_string(s.comparison.matched_max_error) + "/255" : "-", 9)
        << pad(compared ? fixed(100 * s.comparison.failing_fraction, 2) + "%" : "-", 10)
        << (s.status == Status::NotImplemented ? std::string("-") : fixed(s.render_ms, 1)) << "\n";
    if (s.status != Status::Pass) out << "    " << s.message << "\n";
    for (const auto& e : s.gl_errors) out << "    GL reported " << e << " during the student's calls\n";
    if (s.numeric.any())
      out << "    your output had " << s.numeric.nan << " NaN, " << s.numeric.inf << " infinite and " << s.numeric.negative
          << " negative channel values (first at pixel " << s.numeric.first_x << ", " << s.numeric.first_y
          << "); the framebuffer would hide them, the grade does not\n";
  }
  out << "total " << fixed(run.points, 1) << "/" << fixed(run.max_points, 1) << " points, "
      << std::count_if(run.scenes.begin(), run.scenes.end(), [](const auto& s) { return s.status == Status::Pass; })
      << "/" << run.scenes.size() << " scenes pass (" << fixed(run.seconds, 2) << " s)";
  if (!run.scenes.empty() && !run.scenes.front().gl.renderer.empty())
    out << " on " << run.scenes.front().gl.renderer << " (" << run.scenes.front().gl.backend << ", GL "
        << run.scenes.front().gl.version << ")";
  out << "\n";
}

nlohmann::json toJson(const GradeRun& run) {
  nlohmann::json scenes = nlohmann::json::array();
  for (const auto& s : run.scenes) {
    nlohmann::json files = nlohmann::json::object();
    for (const auto& [kind, path] : s.files) files[kind] = path.string();
    scenes.push_back({
        {"id", s.entry.id()}, {"exercise", s.entry.exercise}, {"name", s.entry.name}, {"title", s.title},
        {"file", s.entry.file.string()}, {"visibility", s.entry.visibility == Visibility::Public ? "public" : "hidden"},
        {"functions", s.functions}, {"status", toString(s.status)}, {"message", s.message},
        {"points", s.points}, {"max_points", s.max_points}, {"render_ms", s.render_ms},
        {"tolerance", toleranceJson(s.tolerance)}, {"metrics", comparisonJson(s.comparison)},
        {"gl_errors", s.gl_errors}, {"files", files},
        {"numeric", {{"nan", s.numeric.nan}, {"inf", s.numeric.inf}, {"negative", s.numeric.negative},
                     {"first_pixel", {s.numeric.first_x, s.numeric.first_y}}}},
        {"renderer", {{"backend", s.gl.backend}, {"version", s.gl.version}, {"renderer", s.gl.renderer},
                      {"vendor", s.gl.vendor}}},
    });
  }
  return {{"implementation", run.implementation}, {"points", run.points}, {"max_points", run.max_points},
          {"seconds", run.seconds}, {"all_passed", run.allPassed()}, {"scenes", scenes}};
}

void writeJsonReport(const GradeRun& run, const std::filesystem::path& file) {
  writeFileAtomically(file, toJson(run).dump(2) + "\n");
}

}  // namespace shadelab::grader

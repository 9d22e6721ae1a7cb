#include "shadelab/grader/report.h"

#include "shadelab/grader/localise.h"

#include "shadelab/atomic_file.h"
#include "report/chart_library.h"
#include "report/fixed.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab::grader {

namespace {

using detail::fixed;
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
          {"zero_credit_at", c.zero_credit_at}, {"stiff_pixels", c.stiff_pixels},
          {"failing_stiff_pixels", c.failing_stiff_pixels}, {"worst_pixels", worst},
          {"delta_e", c.perceptual ? nlohmann::json{{"object_pixels", c.object_pixels}, {"mean", c.delta_e_mean},
                                                    {"p95", c.delta_e_p95}, {"max", c.delta_e_max}}
                                   : nlohmann::json()}};
}

nlohmann::json toleranceJson(const Tolerance& t) {
  return {{"channel_threshold", t.channel_threshold}, {"position_tolerance", t.position_tolerance},
          {"max_failing_fraction", t.max_failing_fraction}, {"max_rmse", t.max_rmse},
          {"zero_credit_fraction", t.zero_credit_fraction}, {"why", t.why},
          {"delta_e", t.delta_e ? nlohmann::json{{"mean", t.delta_e->mean}, {"p95", t.delta_e->p95}} : nlohmann::json()}};
}

std::string compilerDescription() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " __VERSION__;
#else
  return "unknown compiler";
#endif
}

namespace {
const GlInfo* firstRenderer(const GradeRun& run) {
  for (const auto& s : run.scenes)
    if (!s.gl.renderer.empty()) return &s.gl;
  return nullptr;
}
}  // namespace

void printTable(const GradeRun& run, std::ostream& out) {
  std::size_t id_width = 5;
  for (const auto& s : run.scenes) id_width = std::max(id_width, s.entry.id().size());
  out << pad("scene", id_width) << "  " << pad("status", 16) << pad("points", 12) << pad("max err", 9)
      << pad("failing", 10) << pad("render ms", 11) << "reference ms\n";
  for (const auto& s : run.scenes) {
    const bool compared = s.status == Status::Pass || s.status == Status::Warn || s.status == Status::Fail;
    out << pad(s.entry.id(), id_width) << "  " << pad(toString(s.status), 16)
        << pad(fixed(s.points, 1) + "/" + fixed(s.max_points, 1), 12)
        << pad(!compared                 ? "-"
               : s.comparison.perceptual ? "dE " + fixed(s.comparison.delta_e_max, 1)
                                         : std::to_string(s.comparison.matched_max_error) + "/255",
               9)
        << pad(compared ? fixed(100 * s.comparison.failing_fraction, 2) + "%" : "-", 10)
        << pad(s.status == Status::NotImplemented ? std::string("-") : fixed(s.render_ms, 1), 11)
        << (s.reference_render_ms > 0 ? fixed(s.reference_render_ms, 1) : std::string("-")) << "\n";
    if (s.status != Status::Pass) out << "    " << s.message << "\n";
    if (!s.localisation.explanation.empty())
      out << "    " << (s.localisation.look_at.empty() ? "" : "look at " + s.localisation.look_at + ": ")
          << s.localisation.explanation << "\n";
    if (s.mistake) {
      out << "    looks like " << (s.mistake->look_alikes.empty() ? "a known mistake: " : "one of these known mistakes: ")
          << s.mistake->mistake.summary << "\n      " << s.mistake->mistake.hint << "\n";
      for (const LookAlike& other : s.mistake->look_alikes)
        out << "    or: " << other.mistake.summary << "\n      " << other.mistake.hint << "\n      "
            << (other.separating_scene.empty() ? "no scene tells these two apart"
                                               : "the scene " + other.separating_scene + " tells these two apart")
            << "\n";
    }
    if (!s.term_summary.empty()) out << "    " << s.term_summary << "\n";
    for (const auto& e : s.gl_errors) out << "    GL reported " << e << " during the student's calls\n";
    for (const auto& h : s.hints) out << "    hint: " << h << "\n";
    if (s.numeric.any())
      out << "    your output had " << s.numeric.nan << " NaN, " << s.numeric.inf << " infinite and " << s.numeric.negative
          << " negative channel values (first at pixel " << s.numeric.first_x << ", " << s.numeric.first_y
          << "); the framebuffer would hide them, the grade does not\n";
  }
  if (!run.unit_groups.empty()) {
    out << "unit tests (one point per task, shared by its tests):\n";
    for (const auto& g : run.unit_groups) {
      out << "  " << pad(g.name, 34) << pad(g.status, 16) << pad(fixed(g.points, 2) + "/" + fixed(g.max_points, 0), 10)
          << g.passed << "/" << g.tests << " tests\n";
      if (g.status != "pass" && !g.message.empty()) out << "    " << g.message.substr(0, g.message.find('\n')) << "\n";
    }
  }
  if (const auto fix = tasksToFix(run); !fix.empty()) {
    out << "fix first:";
    for (const auto& [task, points] : fix) out << " " << task << " (" << fixed(points, 1) << " points);";
    out << "\n";
  }
  const auto accepted = [](const SceneGrade& s) { return s.status == Status::Pass || s.status == Status::Warn; };
  out << "total " << fixed(run.points, 1) << "/" << fixed(run.max_points, 1) << " points, "
      << std::count_if(run.scenes.begin(), run.scenes.end(), accepted) << "/" << run.scenes.size()
      << " scenes pass (" << fixed(run.seconds, 2) << " s)";
  if (const GlInfo* gl = firstRenderer(run)) out << " on " << gl->renderer << " (" << gl->backend << ", GL " << gl->version << ")";
  out << "\n";
  if (!run.held_out_included)
    out << "these are the public checks; held-out scenes are graded when your work is submitted\n";
}

static nlohmann::json tasksJson(const GradeRun& run) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& [task, points] : tasksToFix(run)) tasks.push_back({{"task", task}, {"points", points}});
  return tasks;
}

nlohmann::json toJson(const GradeRun& run) {
  nlohmann::json scenes = nlohmann::json::array();
  for (const auto& s : run.scenes) {
    nlohmann::json files = nlohmann::json::object();
    for (const auto& [kind, path] : s.files) files[kind] = path.string();
    nlohmann::json terms = nlohmann::json::array();
    for (const auto& t : s.terms)
      terms.push_back({{"term", toString(t.term)}, {"rendered", t.rendered}, {"matches", t.matches},
                       {"failing_fraction", t.failing_fraction}, {"max_error", t.max_error}, {"message", t.message}});
    nlohmann::json mistake = nullptr;
    if (s.mistake) {
      nlohmann::json look_alikes = nlohmann::json::array();
      for (const LookAlike& other : s.mistake->look_alikes)
        look_alikes.push_back({{"name", other.mistake.name}, {"summary", other.mistake.summary},
                               {"hint", other.mistake.hint}, {"separating_scene", other.separating_scene}});
      mistake = {{"name", s.mistake->mistake.name}, {"summary", s.mistake->mistake.summary},
                 {"hint", s.mistake->mistake.hint}, {"failing_fraction", s.mistake->failing_fraction},
                 {"look_alikes", look_alikes}};
    }
    scenes.push_back({
        {"id", s.entry.id()}, {"exercise", s.entry.exercise}, {"name", s.entry.name}, {"title", s.title},
        {"file", s.entry.file.string()}, {"visibility", s.entry.visibility == Visibility::Public ? "public" : "hidden"},
        {"functions", s.functions}, {"tests", s.roles.tests}, {"also_calls", s.roles.also_calls},
        {"status", toString(s.status)}, {"message", s.message}, {"term_summary", s.term_summary},
        {"points", s.points}, {"max_points", s.max_points}, {"render_ms", s.render_ms},
        {"reference_render_ms", s.reference_render_ms > 0 ? nlohmann::json(s.reference_render_ms) : nlohmann::json()},
        {"tolerance", toleranceJson(s.tolerance)}, {"metrics", comparisonJson(s.comparison)},
        {"terms", terms}, {"mistake", mistake},
        {"localisation", {{"look_at", s.localisation.look_at}, {"fixed_by", s.localisation.fixed_by},
                          {"failing_units", s.localisation.failing_units},
                          {"substitution_tried", s.localisation.substitution_tried},
                          {"explanation", s.localisation.explanation}}}, {"gl_errors", s.gl_errors}, {"hints", s.hints}, {"files", files},
        {"numeric", {{"nan", s.numeric.nan}, {"inf", s.numeric.inf}, {"negative", s.numeric.negative},
                     {"first_pixel", {s.numeric.first_x, s.numeric.first_y}}}},
        {"renderer", {{"backend", s.gl.backend}, {"version", s.gl.version}, {"renderer", s.gl.renderer},
                      {"vendor", s.gl.vendor}}},
    });
  }
  nlohmann::json renderer = nullptr;
  if (const GlInfo* gl = firstRenderer(run))
    renderer = {{"backend", gl->backend}, {"version", gl->version}, {"renderer", gl->renderer}, {"vendor", gl->vendor}};
  nlohmann::json units = nlohmann::json::array();
  for (const auto& g : run.unit_groups)
    units.push_back({{"exercise", g.exercise}, {"group", g.name}, {"status", g.status}, {"tests", g.tests},
                     {"passed", g.passed}, {"points", g.points}, {"max_points", g.max_points}, {"message", g.message}});
  return {{"implementation", run.implementation}, {"points", run.points}, {"max_points", run.max_points},
          {"unit_tests", units},
          {"isolation", toString(run.isolation)},
          {"tasks_to_fix", tasksJson(run)},
          {"localisation", {{"renders", run.localisation_renders}, {"seconds", run.phase_seconds.count("localisation") ? run.phase_seconds.at("localisation") : 0.0}}},
          {"timings", run.phase_seconds},
          {"machine", run.machine}, {"reference_timing_machine", run.reference_timing_machine},
          {"seconds", run.seconds}, {"all_passed", run.allPassed()}, {"held_out_included", run.held_out_included},
          {"renderer", renderer}, {"compiler", compilerDescription()}, {"scenes", scenes}};
}

void writeJsonReport(const GradeRun& run, const std::filesystem::path& file) {
  writeFileAtomically(file, toJson(run).dump(2) + "\n");
}

void writeReportFolder(const GradeRun& run, const std::filesystem::path& report_dir) {
  std::filesystem::create_directories(report_dir);
  writeJsonReport(run, report_dir / "results.json");
  writeFileAtomically(report_dir / "junit.xml", junitXml(run));
  writeFileAtomically(report_dir / "gradescope.json", gradescopeJson(run).dump(2) + "\n");
  detail::copyChartLibrary(report_dir);  // the page's chart; without it the page says what to install
  writeFileAtomically(report_dir / "index.html", htmlReport(run, report_dir));
}

}  // namespace shadelab::grader

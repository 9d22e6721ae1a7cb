// The HTML report: one page (inline CSS and script) beside the images grade()
// wrote and Chart.js (chart_library.h), so the folder opens from disk and can
// be zipped or served as is. Scenes that need attention come first, fully open; passing ones
// are folded.
#include "shadelab/grader/report.h"
#include "shadelab/grader/localise.h"

#include "report/chart_library.h"
#include "report/markup.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

std::string esc(const std::string& text) { return detail::escapeMarkup(text); }

std::string num(double v, int digits = 2) {
  if (std::isinf(v)) return "&infin;";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string byteColour(const Color4& c) {
  char text[64];
  std::snprintf(text, sizeof text, "%d, %d, %d, %d", toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a));
  return text;
}

std::string swatch(const Color4& c) {
  char text[96];
  std::snprintf(text, sizeof text, "<span class=\"swatch\" style=\"background:rgb(%d,%d,%d)\"></span>", toUnorm8(c.r),
                toUnorm8(c.g), toUnorm8(c.b));
  return text;
}

bool needsAttention(const SceneGrade& s) { return s.status != Status::Pass; }

const char* statusClass(Status s) {
  switch (s) {
    case Status::Pass: return "pass";
    case Status::Warn: return "warn";
    case Status::Fail: return "fail";
    case Status::NotImplemented: return "todo";
    default: return "error";
  }
}

class Page {
 public:
  Page(const GradeRun& run, const fs::path& dir) : run_(run), dir_(fs::absolute(dir)) {}

  std::string build() {
    head();
    summary();
    timing();
    out_ << "<section id=\"scenes\"><h2>Scenes</h2>\n"
         << "<p class=\"filters\"><label><input type=\"checkbox\" id=\"only-attention\"> only scenes that need "
            "attention</label></p>\n";
    std::vector<const SceneGrade*> order;
    for (const auto& s : run_.scenes) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto* a, const auto* b) { return needsAttention(*a) && !needsAttention(*b); });
    for (const SceneGrade* s : order) card(*s);
    out_ << "</section>\n";
    tail();
    return out_.str();
  }

 private:
  std::string image(const SceneGrade& s, const std::string& kind) const {
    const auto it = s.files.find(kind);
    if (it == s.files.end()) return "";
    return fs::proximate(fs::absolute(it->second), dir_).generic_string();
  }

  void head() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::string renderer = "not rendered", version = "-";
    for (const auto& s : run_.scenes)
      if (!s.gl.renderer.empty()) {
        renderer = s.gl.renderer + " (" + s.gl.backend + ")";
        version = s.gl.version;
        break;
      }
    out_ << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         << "<title>shadelab report: " << esc(run_.implementation) << "</title>\n<style>" << kStyle << "</style>\n"
         << (chartShown() ? std::string("<script src=\"") + detail::kChartLibraryFile + "\"></script>\n" : "")
         << "</head><body>\n<header><h1>shadelab report</h1>\n<p class=\"meta\">implementation <b>"
         << esc(run_.implementation) << "</b> &middot; renderer <b id=\"renderer\">" << esc(renderer)
         << "</b> &middot; GL <b>" << esc(version) << "</b> &middot; compiler <b>" << esc(compilerDescription())
         << "</b> &middot; " << date << "</p></header>\n";
  }

  void summary() {
    std::map<Status, int> counts;
    struct Exercise { double points = 0, max = 0; int scenes = 0, accepted = 0; };
    std::map<std::string, Exercise> exercises;
    for (const auto& s : run_.scenes) {
      ++counts[s.status];
      Exercise& e = exercises[s.entry.exercise];
      e.points += s.points;
      e.max += s.max_points;
      ++e.scenes;
      e.accepted += s.status == Status::Pass || s.status == Status::Warn;
    }
    out_ << "<section id=\"summary\"><div class=\"total\"><span class=\"score\">" << num(run_.points, 1) << "</span> / "
         << num(run_.max_points, 1) << " points</div>\n<p class=\"counts\">";
    for (const auto& [status, n] : counts)
      out_ << "<span class=\"badge " << statusClass(status) << "\">" << n << " " << toString(status) << "</span> ";
    out_ << "</p>\n";
    if (!run_.held_out_included)
      out_ << "<p class=\"note\">These are the public checks. Held-out scenes are graded when your work is "
              "submitted.</p>\n";
    out_ << "<table class=\"exercises\"><tr><th>exercise</th><th>scenes passing</th><th>points</th></tr>\n";
    for (const auto& [name, e] : exercises)
      out_ << "<tr><td>" << esc(name) << "</td><td>" << e.accepted << " / " << e.scenes << "</td><td>" << num(e.points)
           << " / " << num(e.max) << "</td></tr>\n";
    out_ << "</table>\n";
    if (const auto fix = tasksToFix(run_); !fix.empty()) {
      out_ << "<p class=\"fix-first\"><b>Fix first:</b>";
      for (const auto& [task, points] : fix) out_ << " <code>" << esc(task) << "</code> (" << num(points) << " points)";
      out_ << "</p>\n";
    }
    if (!run_.unit_groups.empty()) {
      out_ << "<table class=\"units\"><caption>unit tests: one point per task, shared by its tests</caption>"
              "<tr><th>task</th><th>status</th><th>tests</th><th>points</th><th>first failure</th></tr>\n";
      for (const auto& g : run_.unit_groups)
        out_ << "<tr><td>" << esc(g.name) << "</td><td><span class=\"badge "
             << (g.status == "pass" ? "pass" : g.status == "not implemented" ? "todo" : "fail") << "\">" << esc(g.status)
             << "</span></td><td>" << g.passed << " / " << g.tests << "</td><td>" << num(g.points) << "</td><td>"
             << esc(g.message.substr(0, 160)) << "</td></tr>\n";
      out_ << "</table>\n";
    }
    out_ << "<p class=\"note\">Graded in " << num(run_.seconds) << " s.</p></section>\n";
  }

  // Scenes that rendered and were compared: the chart's points.
  std::vector<const SceneGrade*> compared() const {
    std::vector<const SceneGrade*> out;
    for (const auto& s : run_.scenes)
      if (s.render_ms > 0 && s.comparison.width > 0) out.push_back(&s);
    return out;
  }
  // The chart says something only where some scene has an error to show.
  bool chartShown() const {
    for (const SceneGrade* s : compared())
      if (s->comparison.matched_rmse > 0) return true;
    return false;
  }

  // The slowest scenes beside the reference's times, then the error against
  // render time (one point per scene) where there is an error to show.
  void timing() {
    std::vector<const SceneGrade*> scenes = compared();
    if (scenes.empty()) return;
    std::stable_sort(scenes.begin(), scenes.end(), [](const auto* a, const auto* b) { return a->render_ms > b->render_ms; });
    out_ << "<section id=\"timing\"><h2>Render time</h2>\n<p>Your slowest scenes:</p><ol class=\"slowest\">\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(5, scenes.size()); ++i) {
      const SceneGrade& s = *scenes[i];
      out_ << "<li><a href=\"#" << anchor(s) << "\">" << esc(s.entry.id()) << "</a> " << num(s.render_ms, 1) << " ms";
      if (s.reference_render_ms > 0)
        out_ << " (the reference: " << num(s.reference_render_ms, 1) << " ms, " << num(s.render_ms / s.reference_render_ms, 1)
             << "&times;)";
      out_ << "</li>\n";
    }
    out_ << "</ol>\n<p class=\"note\">Times are the render's own (drawing, shading, read-back), one render each, on "
         << esc(run_.machine) << ".";
    if (!run_.reference_timing_machine.empty())
      out_ << " The reference's: the solutions' median of 5, on " << esc(run_.reference_timing_machine)
           << (run_.reference_timing_machine == run_.machine ? "" : " (another machine: compare with care)") << ".";
    out_ << "</p>\n";
    if (!chartShown()) {
      out_ << "<p class=\"note\">Every rendered scene matches its reference exactly: no error to chart against time.</p></section>\n";
      return;
    }
    nlohmann::json points = nlohmann::json::array();
    for (const SceneGrade* s : scenes)
      points.push_back({{"id", s->entry.id()}, {"anchor", anchor(*s)}, {"ms", s->render_ms},
                        {"reference_ms", s->reference_render_ms}, {"rmse", s->comparison.matched_rmse},
                        {"status", statusClass(s->status)}});
    out_ << "<h3>Error against render time</h3>\n<div id=\"chart-box\"><canvas id=\"chart\" role=\"img\" "
            "aria-label=\"error against render time\"></canvas></div>\n<p class=\"note\" id=\"floor\"></p>\n"
         << "<script>\nconst scenePoints = " << detail::scriptJson(points) << ";\n" << detail::chartHelpersScript()
         << kChartScript << "</script></section>\n";
  }

  static std::string anchor(const SceneGrade& s) {
    std::string id = s.entry.id();
    std::replace(id.begin(), id.end(), '/', '-');
    return id;
  }

  void card(const SceneGrade& s) {
    const bool open = needsAttention(s);
    out_ << "<article class=\"card " << statusClass(s.status) << "\" id=\"" << anchor(s) << "\" data-status=\""
         << statusClass(s.status) << "\">\n<details" << (open ? " open" : "") << "><summary><span class=\"badge "
         << statusClass(s.status) << "\">" << toString(s.status) << "</span> <b>" << esc(s.entry.id()) << "</b> "
         << esc(s.title) << (s.entry.visibility == Visibility::Hidden ? " <i>(held-out)</i>" : "")
         << " <span class=\"points\">" << num(s.points) << " / " << num(s.max_points) << "</span></summary>\n";
    if (!s.message.empty()) out_ << "<p class=\"reason\">" << esc(s.message) << "</p>\n";
    if (!s.localisation.explanation.empty())
      out_ << "<p class=\"look-at\">" << (s.localisation.look_at.empty() ? "" : "<b>Look at <code>" + esc(s.localisation.look_at) + "</code></b>: ")
           << esc(s.localisation.explanation) << "</p>\n";
    if (s.mistake) {
      const MistakeMatch& m = *s.mistake;
      out_ << "<p class=\"mistake\"><b>Looks like "
           << (m.look_alikes.empty() ? "a known mistake:" : "one of these known mistakes, which render this scene the same:")
           << "</b> " << esc(m.mistake.summary) << "<br>" << esc(m.mistake.hint);
      for (const LookAlike& other : m.look_alikes)
        out_ << "<br><b>Or:</b> " << esc(other.mistake.summary) << "<br>" << esc(other.mistake.hint) << "<br><i>"
             << (other.separating_scene.empty() ? "No scene tells these two apart."
                                                : "The scene " + esc(other.separating_scene) + " tells these two apart.")
             << "</i>";
      out_ << "</p>\n";
    }
    if (!s.term_summary.empty()) out_ << "<p class=\"terms\"><b>Term by term:</b> " << esc(s.term_summary) << "</p>\n";
    for (const auto& e : s.gl_errors) out_ << "<p class=\"reason\">GL reported " << esc(e) << "</p>\n";
    for (const auto& h : s.hints) out_ << "<p class=\"hint\"><b>Hint:</b> " << esc(h) << "</p>\n";
    if (s.numeric.any())
      out_ << "<p class=\"reason\">Your output held " << s.numeric.nan << " NaN, " << s.numeric.inf << " infinite and "
           << s.numeric.negative << " negative values (first at pixel " << s.numeric.first_x << ", " << s.numeric.first_y
           << ").</p>\n";
    terms(s);  // the breakdown before the images (docs/grading.md, "Feedback")
    views(s);
    worstPixels(s);
    metrics(s);
    functions("tests:", s.roles.tests);
    functions("also calls:", s.roles.also_calls);
    out_ << "</details></article>\n";
  }

  void functions(const char* label, const std::vector<std::string>& names) {
    if (names.empty()) return;
    out_ << "<p class=\"functions\">" << label;
    for (const auto& f : names) out_ << " <code>" << esc(f) << "</code>";
    out_ << "</p>\n";
  }

  void views(const SceneGrade& s) {
    const std::string actual = image(s, "actual"), expected = image(s, "expected");
    if (actual.empty()) return;
    const std::string heat = image(s, "heatmap"), diff = image(s, "difference"), stiff = image(s, "stiff");
    out_ << "<div class=\"views\" data-view=\"side\"><div class=\"tabs\">"
         << "<button data-view=\"side\">side by side</button>";
    if (!expected.empty()) out_ << "<button data-view=\"slider\">slider</button><button data-view=\"onion\">onion</button>";
    if (!heat.empty()) out_ << "<button data-view=\"heatmap\">heatmap</button>";
    if (!diff.empty()) out_ << "<button data-view=\"difference\">difference &times;8</button>";
    if (!stiff.empty()) out_ << "<button data-view=\"stiff\">stiff pixels</button>";
    out_ << "</div>\n<div class=\"view side\"><figure><img loading=\"lazy\" src=\"" << esc(actual)
         << "\" alt=\"your render\"><figcaption>yours</figcaption></figure>";
    if (!expected.empty())
      out_ << "<figure><img loading=\"lazy\" src=\"" << esc(expected)
           << "\" alt=\"reference\"><figcaption>reference</figcaption></figure>";
    out_ << "</div>\n";
    if (!expected.empty())
      out_ << "<div class=\"view stack\"><div class=\"stack-box\"><img loading=\"lazy\" src=\"" << esc(expected)
           << "\" alt=\"reference\"><img loading=\"lazy\" class=\"over\" src=\"" << esc(actual)
           << "\" alt=\"your render\"></div><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" "
              "aria-label=\"blend\"><p class=\"note\">left: yours, right: reference</p></div>\n";
    if (!heat.empty())
      out_ << "<div class=\"view heatmap\"><img loading=\"lazy\" src=\"" << esc(heat)
           << "\" alt=\"error heatmap\"><p class=\"note\">matched error: black 0, bright yellow &ge; 32/255</p></div>\n";
    if (!diff.empty())
      out_ << "<div class=\"view difference\"><img loading=\"lazy\" src=\"" << esc(diff)
           << "\" alt=\"difference\"><p class=\"note\">|yours &minus; reference| &times; 8</p></div>\n";
    if (!stiff.empty())
      out_ << "<div class=\"view stiff\"><img loading=\"lazy\" src=\"" << esc(stiff)
           << "\" alt=\"stiff pixels\"><p class=\"note\">magenta: the " << s.comparison.stiff_pixels
           << " pixels where the scene is stiff (a few ulps move the reference itself); a difference there is "
              "allowed up to the envelope</p></div>\n";
    out_ << "</div>\n";
  }

  void worstPixels(const SceneGrade& s) {
    if (s.comparison.worst.empty()) return;
    out_ << "<table class=\"worst\"><caption>worst pixels (row 0 at the top)</caption><tr><th>x, y</th><th>"
         << (s.comparison.perceptual ? "&Delta;E (CIEDE2000)" : "error") << "</th><th>yours (0-255)</th><th>reference</th></tr>\n";
    for (const auto& p : s.comparison.worst)
      out_ << "<tr><td>" << p.x << ", " << p.y << "</td><td>" << p.error << "</td><td>" << swatch(p.actual)
           << byteColour(p.actual) << "</td><td>" << swatch(p.expected) << byteColour(p.expected) << "</td></tr>\n";
    out_ << "</table>\n";
  }

  void terms(const SceneGrade& s) {
    if (s.terms.empty()) return;
    out_ << "<div class=\"terms\"><h4>Lighting terms, each alone</h4><div class=\"term-grid\">\n";
    for (const auto& t : s.terms) {
      const std::string name = toString(t.term);
      out_ << "<figure class=\"term " << (t.matches ? "pass" : "fail") << "\"><figcaption><b>" << name << "</b> "
           << (t.rendered ? (t.matches ? "matches" : "differs (" + num(100 * t.failing_fraction) + "% of pixels)")
                          : esc(t.message))
           << "</figcaption>";
      for (const char* who : {"actual", "expected"}) {
        const std::string file = image(s, name + "." + who);
        if (!file.empty())
          out_ << "<img loading=\"lazy\" src=\"" << esc(file) << "\" alt=\"" << name << " " << who << "\" title=\""
               << (std::string(who) == "actual" ? "yours" : "reference") << "\">";
      }
      out_ << "</figure>\n";
    }
    out_ << "</div><p class=\"note\">in each pair: yours, then the reference</p></div>\n";
  }

  void metrics(const SceneGrade& s) {
    const Comparison& c = s.comparison;
    const Tolerance& t = s.tolerance;
    out_ << "<dl class=\"metrics\"><dt>render time</dt><dd>" << num(s.render_ms, 1) << " ms"
         << (s.reference_render_ms > 0 ? " (the reference: " + num(s.reference_render_ms, 1) + " ms)" : "") << "</dd>";
    if (c.perceptual && t.delta_e) {  // a look (docs/grading.md, "Looks")
      out_ << "<dt>CIEDE2000</dt><dd>mean " << num(c.delta_e_mean) << ", 95th percentile " << num(c.delta_e_p95)
           << ", max " << num(c.delta_e_max) << " over the object's " << c.object_pixels << " pixels</dd><dt>tolerance</dt><dd>mean &le; "
           << num(t.delta_e->mean) << ", 95th percentile &le; " << num(t.delta_e->p95)
           << (t.why.empty() ? "" : " &mdash; " + esc(t.why)) << "</dd></dl>\n";
      return;
    }
    if (c.width > 0)
      out_ << "<dt>max error</dt><dd>" << num(c.max_error, 0) << "/255 (" << c.matched_max_error << " after &plusmn;"
           << t.position_tolerance << " px)</dd><dt>RMSE</dt><dd>" << num(c.rmse) << " (" << num(c.matched_rmse)
           << " matched)</dd><dt>PSNR</dt><dd>" << num(c.psnr, 1) << " dB</dd><dt>mean error</dt><dd>"
           << num(c.mean_error, 3) << "</dd><dt>failing</dt><dd>" << c.failing_pixels << " px ("
           << num(100 * c.failing_fraction, 3) << "%)</dd>";
    out_ << "<dt>tolerance</dt><dd>" << t.channel_threshold << "/255 per channel, &plusmn;" << t.position_tolerance
         << " px, " << num(100 * t.max_failing_fraction, 3) << "% may fail, RMSE &le; " << num(t.max_rmse)
         << ", no credit at " << num(100 * t.zero_credit_fraction, 1) << "%" << (t.why.empty() ? "" : " &mdash; " + esc(t.why))
         << "</dd></dl>\n";
  }

  void tail() { out_ << "<script>" << kScript << "</script>\n</body></html>\n"; }

  static constexpr const char* kStyle = R"css(
body{font:15px/1.45 system-ui,sans-serif;margin:0 auto;max-width:1100px;padding:0 16px 48px;color:#1d1f24;background:#f6f7f9}
header h1{margin:16px 0 4px}.meta,.note{color:#555;font-size:13px}
section{background:#fff;border:1px solid #dde1e6;border-radius:8px;padding:12px 16px;margin:14px 0}
.total{font-size:22px}.score{font-size:40px;font-weight:700}
.badge{display:inline-block;padding:1px 8px;border-radius:10px;font-size:13px;font-weight:600;color:#fff}
.badge.pass{background:#1a7f37}.badge.warn{background:#b58100}
.badge.fail{background:#cf222e}.badge.todo{background:#6e7781}.badge.error{background:#8250df}
table{border-collapse:collapse;margin:8px 0}td,th{border-bottom:1px solid #e5e7eb;padding:3px 10px;text-align:left;font-size:13px}
#chart-box{position:relative;height:360px}.slowest{margin:4px 0}.no-chart{padding:12px;background:#fff8c5;border-radius:6px}
.card{border-left:5px solid #1a7f37;background:#fff;margin:10px 0;padding:6px 12px;border-radius:6px}
.card.fail{border-left-color:#cf222e}.card.warn{border-left-color:#b58100}.card.todo{border-left-color:#6e7781}.card.error{border-left-color:#8250df}
summary{cursor:pointer;padding:4px 0}.points{float:right;font-variant-numeric:tabular-nums}
.reason{margin:6px 0}.hint{margin:6px 0;border-left:4px solid #8250df;padding:2px 10px}.mistake{background:#fff8c5;border:1px solid #d4a72c;padding:6px 10px;border-radius:6px}
.tabs button{border:1px solid #c9ced6;background:#f3f4f6;padding:3px 10px;border-radius:4px;cursor:pointer;margin-right:4px}
.tabs button.active{background:#0969da;color:#fff;border-color:#0969da}
.view{display:none;margin:8px 0}.views[data-view=side] .side,.views[data-view=slider] .stack,.views[data-view=onion] .stack,
.views[data-view=heatmap] .heatmap,.views[data-view=difference] .difference,.views[data-view=stiff] .stiff{display:block}
.side figure{display:inline-block;margin:0 12px 0 0}figure{margin:0}figcaption{font-size:12px;color:#555}
img{image-rendering:pixelated;width:256px;height:auto;background:#000}
.stack-box{position:relative;display:inline-block;line-height:0}.stack-box img.over{position:absolute;left:0;top:0}
.stack input{display:block;width:256px}
.term-grid{display:flex;flex-wrap:wrap;gap:12px}.term img{width:128px;margin-right:4px}.term.fail figcaption b{color:#cf222e}
dl.metrics{display:grid;grid-template-columns:max-content 1fr;gap:2px 12px;font-size:13px}dt{color:#555}dd{margin:0}
.swatch{display:inline-block;width:12px;height:12px;border:1px solid #999;margin-right:4px;vertical-align:middle}
.look-at{background:#eef6ff;border-left:4px solid #0969da;padding:6px 10px}.fix-first code,.functions code{font-size:12px;background:#f3f4f6;padding:0 4px;border-radius:3px}
body.only-attention .card.pass{display:none}
)css";

  // One dataset per status, coloured as the badges; a point links to its card.
  static constexpr const char* kChartScript = R"js(
(function(){
  if (typeof Chart === 'undefined') { shadelabNoChart('chart-box'); return; }
  const colours = {pass: '#1a7f37', warn: '#b58100', fail: '#cf222e', error: '#8250df', todo: '#6e7781'};
  const positive = scenePoints.map(p => p.rmse).filter(v => v > 0);
  const floor = Math.min(...positive) / 2;
  const datasets = Object.keys(colours).map(status => ({
    label: status, borderColor: colours[status], backgroundColor: colours[status] + 'b0', pointRadius: 5, pointHoverRadius: 8,
    data: scenePoints.filter(p => p.status === status).map(p => ({x: p.ms, y: Math.max(p.rmse, floor), p}))
  })).filter(d => d.data.length > 0);
  new Chart(document.getElementById('chart'), {
    type: 'scatter', data: {datasets},
    options: {animation: false, maintainAspectRatio: false,
      onClick: (event, elements) => { if (elements.length) location.hash = datasets[elements[0].datasetIndex].data[elements[0].index].p.anchor; },
      plugins: {legend: {position: 'bottom'}, tooltip: {callbacks: {label: c => {
        const p = c.raw.p;
        return p.id + ': ' + p.ms.toFixed(1) + ' ms' + (p.reference_ms > 0 ? ' (reference ' + p.reference_ms.toFixed(1) + ' ms)' : '') +
               ', matched RMSE ' + p.rmse.toFixed(2);
      }}}},
      scales: {
        x: {type: 'logarithmic', title: {display: true, text: 'render time, ms'}, ticks: {callback: shadelabLogTick, autoSkip: false}},
        y: {type: 'logarithmic', title: {display: true, text: 'matched RMSE against the reference (8-bit steps)'},
            ticks: {callback: shadelabLogTick, autoSkip: false}}}}});
  if (positive.length < scenePoints.length)
    document.getElementById('floor').textContent = 'Scenes without error are drawn at ' + floor.toPrecision(2) + ', below the smallest error.';
})();
)js";

  static constexpr const char* kScript = R"js(
(function(){
  function show(views, view){
    views.dataset.view = view;
    views.querySelectorAll('.tabs button').forEach(function(b){ b.classList.toggle('active', b.dataset.view === view); });
    var over = views.querySelector('img.over'), range = views.querySelector('.stack input');
    if (over && range) apply(views, over, range.value);
  }
  function apply(views, over, value){
    if (views.dataset.view === 'onion') { over.style.clipPath = 'none'; over.style.opacity = value / 100; }
    else { over.style.opacity = 1; over.style.clipPath = 'inset(0 ' + (100 - value) + '% 0 0)'; }
  }
  document.querySelectorAll('.views').forEach(function(views){
    views.querySelectorAll('.tabs button').forEach(function(b){ b.addEventListener('click', function(){ show(views, b.dataset.view); }); });
    var range = views.querySelector('.stack input'), over = views.querySelector('img.over');
    if (range && over) range.addEventListener('input', function(){ apply(views, over, range.value); });
    show(views, 'side');
  });
  var only = document.getElementById('only-attention');
  if (only) only.addEventListener('change', function(){ document.body.classList.toggle('only-attention', only.checked); });
  document.body.dataset.ready = 'yes';
})();
)js";

  const GradeRun& run_;
  fs::path dir_;
  std::ostringstream out_;
};

}  // namespace

std::string htmlReport(const GradeRun& run, const fs::path& report_dir) { return Page(run, report_dir).build(); }

}  // namespace shadelab::grader

#include "sweep/sweep_page.h"

#include "report/chart_library.h"
#include "report/fixed.h"
#include "report/markup.h"
#include "shadelab/atomic_file.h"

#include <cstdio>
#include <sstream>

namespace shadelab::grader {

namespace {

using detail::fixed;

std::string esc(const std::string& text) { return detail::escapeMarkup(text); }

constexpr const char* kStyle = R"CSS(
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1100px; color: #1f2328; padding: 0 16px; }
h1 { font-size: 22px; margin-bottom: 4px; } .meta { color: #57606a; margin-top: 0; }
#chart-box { position: relative; height: 540px; border: 1px solid #d0d7de; border-radius: 6px; padding: 8px; }
#table-box { overflow-x: auto; }
table { border-collapse: collapse; margin-top: 16px; width: 100%; font-size: 13px; }
th, td { border-bottom: 1px solid #d8dee4; padding: 3px 8px; text-align: right; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; } tr.frontier td { font-weight: 600; background: #f0f7ff; }
tr.failed td { color: #cf222e; } .no-chart { padding: 16px; background: #fff8c5; border-radius: 6px; }
.mark { color: #0969da; }
)CSS";

// One dataset per value of the first axis; the frontier as a line; the points
// within the timing noise of the frontier ringed.
constexpr const char* kScript = R"JS(
const palette = ['#cf222e', '#0969da', '#1a7f37', '#8250df', '#bf8700', '#e85aad', '#1b7c83', '#6e7781'];
// The nearest of 1, 2, 5 times a power of ten below (above) v: the axis ends.
function niceBelow(v) {
  const e = Math.pow(10, Math.floor(Math.log10(v)));
  return [5, 2, 1].map(k => k * e).find(n => n <= v) || e;
}
function niceAbove(v) {
  const e = Math.pow(10, Math.floor(Math.log10(v)));
  return [1, 2, 5, 10].map(k => k * e).find(n => n >= v) || 10 * e;
}
function draw() {
  if (typeof Chart === 'undefined') { shadelabNoChart('chart-box'); return; }
  const series = sweep.parameters[0].name;
  const ok = sweep.points.filter(p => p.wall_ms);
  const positive = ok.map(p => p.converged.rmse).filter(v => v > 0);
  const floor = positive.length ? Math.min(...positive) / 2 : 0.01;
  const ys = ok.map(p => Math.max(p.converged.rmse, floor));
  const point = p => ({ x: p.wall_ms.median, y: Math.max(p.converged.rmse, floor), xMin: p.wall_ms.min,
                        xMax: p.wall_ms.max, point: p });
  const datasets = sweep.parameters[0].values.map((value, i) => ({
    label: series + ' ' + value, errorBars: true, borderColor: palette[i % palette.length],
    backgroundColor: palette[i % palette.length] + 'b0', pointRadius: 5, pointHoverRadius: 8,
    data: ok.filter(p => p.settings[series] === value).map(point) }));
  datasets.push({ label: 'frontier (less error than every faster configuration)', type: 'line',
    borderColor: '#1f2328', backgroundColor: '#1f2328', borderWidth: 1.5, pointRadius: 0, stepped: 'after',
    data: ok.filter(p => p.frontier).map(point) });
  datasets.push({ label: 'off the frontier by less than the timing noise', borderColor: '#1f2328',
    backgroundColor: 'transparent', borderWidth: 1.5, pointRadius: 9, pointHoverRadius: 9,
    data: ok.filter(p => p.within_noise).map(point) });
  new Chart(document.getElementById('chart'), {
    type: 'scatter', data: { datasets }, plugins: [shadelabErrorBars],
    options: { animation: false, maintainAspectRatio: false,
      plugins: {
        title: { display: true, text: sweep.scene + ': error against render time (log-log)' },
        legend: { position: 'bottom' },
        tooltip: { callbacks: { label: c => {
          const p = c.raw.point;
          return [p.label, 'render ' + p.wall_ms.median.toFixed(1) + ' ms [' + p.wall_ms.min.toFixed(1) + '-' +
                  p.wall_ms.max.toFixed(1) + '], CPU ' + p.cpu_ms.median.toFixed(1) + ' ms',
                  'RMSE ' + p.converged.rmse.toFixed(3) + ', max ' + p.converged.max_error + ', failing ' +
                  (100 * p.converged.failing_share).toFixed(2) + '%, mean dE00 ' + p.converged.delta_e_mean.toFixed(2)]
            .concat(p.reference ? ['against the scene\'s reference: ' + (p.reference.passes ? 'passes' : 'fails') +
                                   ' (RMSE ' + p.reference.rmse.toFixed(2) + ')'] : []);
        } } } },
      scales: {
        x: { type: 'logarithmic', min: niceBelow(Math.min(...ok.map(p => p.wall_ms.min))),
             max: niceAbove(Math.max(...ok.map(p => p.wall_ms.max))), title: { display: true, text: 'render time, ms (median; bars: min-max of ' + sweep.repeats + ')' },
             ticks: { callback: shadelabLogTick, autoSkip: false } },
        y: { type: 'logarithmic', min: niceBelow(Math.min(...ys)), max: niceAbove(Math.max(...ys)), title: { display: true, text: 'RMSE against the converged render (8-bit steps)' },
             ticks: { callback: shadelabLogTick, autoSkip: false } } } } });
  document.getElementById('floor').textContent = positive.length < ok.length ?
    'An error of 0 is drawn at ' + floor.toPrecision(2) + ', below the smallest error measured.' : '';
}
draw();
)JS";

}  // namespace

void writeSweepPage(const SweepResult& r, const nlohmann::json& json, const std::filesystem::path& dir) {
  detail::copyChartLibrary(dir);
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>sweep: " << esc(r.scene)
       << "</title>\n<style>" << kStyle << "</style>\n<script src=\"" << detail::kChartLibraryFile
       << "\"></script>\n</head><body>\n<h1>Error against render time: " << esc(r.scene) << "</h1>\n"
       << "<p class=\"meta\">" << esc(r.kind) << " scene &middot; " << r.points.size() << " configurations, each rendered "
       << r.repeats << " times in interleaved rounds &middot; " << esc(r.machine.cpu) << ", " << r.machine.cores
       << " cores, " << esc(r.machine.renderer) << " &middot; load " << fixed(r.machine.load_before, 2) << " before, "
       << fixed(r.machine.load_after, 2) << " after</p>\n"
       << "<p>Error is measured against the <b>converged render</b> (" << esc(settingsText(r.converged)) << ", "
       << fixed(r.converged_ms, 1) << " ms)" << (r.held.empty() ? "" : "; held: " + esc(settingsText(r.held)))
       << ". Times are the render's own: drawing, shading and read-back, without the GL context's creation. "
          "<span id=\"floor\"></span></p>\n"
       << "<div id=\"chart-box\"><canvas id=\"chart\" role=\"img\" aria-label=\"error against render time\"></canvas></div>\n"
       << "<div id=\"table-box\"><table id=\"points\"><tr>";
  for (const auto& a : r.parameters) page << "<th>" << esc(a.name) << "</th>";
  page << "<th>render ms (median)</th><th>min-max</th><th>CPU ms</th><th>RMSE</th><th>max</th><th>failing %</th>"
          "<th>mean &Delta;E00</th><th>p95 &Delta;E00</th>"
       << (r.has_reference ? "<th>against the reference</th>" : "") << "<th></th></tr>\n";
  for (const auto& p : r.points) {
    page << "<tr class=\"" << (!p.failure.empty() ? "failed" : p.frontier ? "frontier" : "") << "\">";
    for (const auto& s : p.settings) page << "<td>" << esc(s.second) << "</td>";
    if (!p.failure.empty()) {
      page << "<td colspan=\"9\">" << esc(p.failure) << "</td></tr>\n";
      continue;
    }
    page << "<td>" << fixed(p.wall_ms.median, 1) << "</td><td>" << fixed(p.wall_ms.min, 1) << "-"
         << fixed(p.wall_ms.max, 1) << "</td><td>" << fixed(p.cpu_ms.median, 1) << "</td><td>"
         << fixed(p.converged.rmse, 3) << "</td><td>" << fixed(p.converged.max_error, 0) << "</td><td>"
         << fixed(100 * p.converged.failing_share, 2) << "</td><td>" << fixed(p.converged.delta_e_mean, 2) << "</td><td>"
         << fixed(p.converged.delta_e_p95, 2) << "</td>";
    if (r.has_reference)
      page << "<td>" << (!p.reference ? "-" : (p.reference->passes ? "passes" : "fails") + std::string(" (RMSE ") +
                                                   fixed(p.reference->rmse, 2) + ")") << "</td>";
    page << "<td class=\"mark\">" << (p.frontier ? "frontier" : p.within_noise ? "within noise" : "") << "</td></tr>\n";
  }
  page << "</table></div>\n<script>\nconst sweep = " << detail::scriptJson(json) << ";\n" << detail::chartHelpersScript()
       << kScript << "</script>\n</body></html>\n";
  writeFileAtomically(dir / "index.html", page.str());
}

}  // namespace shadelab::grader

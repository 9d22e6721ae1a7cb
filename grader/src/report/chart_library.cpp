#include "report/chart_library.h"

#include "shadelab/atomic_file.h"

#include <cstdlib>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

bool copyChartLibrary(const fs::path& dir) {
  const char* override_path = std::getenv("SHADELAB_CHARTJS");
  const fs::path library = override_path && *override_path ? fs::path(override_path)
                                                            : fs::path("/usr/share/javascript/chart.js/chart.min.js");
  std::error_code error;
  if (!fs::is_regular_file(library, error)) return false;
  copyFileAtomically(library, dir / kChartLibraryFile);
  return true;
}

std::string scriptJson(const nlohmann::json& value) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += "<\\";
    else out += text[i];
  }
  return out;
}

const char* chartHelpersScript() {
  return R"JS(
function shadelabLogTick(value) {
  if (!(value > 0)) return '';
  const mantissa = value / Math.pow(10, Math.floor(Math.log10(value) + 1e-9));
  return [1, 2, 5].some(k => Math.abs(mantissa - k) < 1e-6) ? String(+value.toPrecision(3)) : '';
}
const shadelabErrorBars = {
  id: 'shadelabErrorBars',
  afterDatasetsDraw(chart) {
    const ctx = chart.ctx, x = chart.scales.x, y = chart.scales.y;
    chart.data.datasets.forEach((dataset, d) => {
      if (!dataset.errorBars || !chart.isDatasetVisible(d)) return;
      ctx.save();
      ctx.strokeStyle = dataset.borderColor;
      ctx.lineWidth = 1.2;
      for (const p of dataset.data) {
        if (p.xMin === undefined) continue;
        const left = x.getPixelForValue(p.xMin), right = x.getPixelForValue(p.xMax), py = y.getPixelForValue(p.y);
        ctx.beginPath();
        ctx.moveTo(left, py); ctx.lineTo(right, py);
        ctx.moveTo(left, py - 4); ctx.lineTo(left, py + 4);
        ctx.moveTo(right, py - 4); ctx.lineTo(right, py + 4);
        ctx.stroke();
      }
      ctx.restore();
    });
  }
};
function shadelabNoChart(id) {
  const box = document.getElementById(id);
  box.outerHTML = '<p class="no-chart">The chart needs Chart.js beside this page (chart.min.js): ' +
    'install Debian\'s libjs-chart.js (scripts/setup does) and write the page again. The table below has every number.</p>';
}
)JS";
}

}  // namespace shadelab::grader::detail

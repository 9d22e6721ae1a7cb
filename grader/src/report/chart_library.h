// Charts in the HTML pages (internal): Chart.js as Debian's libjs-chart.js
// installs it (scripts/packages.txt), copied beside the page so that the folder
// opens from disk with no network, and the helpers both pages' charts share.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace shadelab::grader::detail {

inline constexpr const char* kChartLibraryFile = "chart.min.js";

// Copies Chart.js into `dir` as kChartLibraryFile; false when it is not
// installed (SHADELAB_CHARTJS names another copy). The page then shows its
// table and says what to install.
bool copyChartLibrary(const std::filesystem::path& dir);

// JSON inside a <script> element: "</" written as "<\/" so no string in it can close the element.
std::string scriptJson(const nlohmann::json& value);

// JavaScript both charts use: shadelabLogTick (labels 1, 2 and 5 times a power
// of ten on a log axis), shadelabErrorBars (a plugin drawing each point's
// xMin..xMax as a horizontal bar), and shadelabNoChart(id) (what the page shows
// when Chart.js is missing).
const char* chartHelpersScript();

}  // namespace shadelab::grader::detail

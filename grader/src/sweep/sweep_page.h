// The sweep as a page (internal): DIR/index.html with its chart (Chart.js,
// copied beside it as chart.min.js) and the table of every configuration.
#pragma once

#include "shadelab/grader/sweep.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace shadelab::grader {

// `json` is the sweep as sweep.json holds it; the chart reads its points.
void writeSweepPage(const SweepResult& result, const nlohmann::json& json, const std::filesystem::path& dir);

}  // namespace shadelab::grader

// A sweep as a table on the terminal, as CSV and as JSON.
#include "shadelab/grader/sweep.h"

#include "shadelab/atomic_file.h"
#include "report/fixed.h"
#include "sweep/sweep_page.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace shadelab::grader {

namespace {

using detail::fixed;

// A CSV field in quotes, its quotes doubled (RFC 4180).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out + "\"";
}

nlohmann::json intervalJson(const Interval& i) { return {{"median", i.median}, {"min", i.min}, {"max", i.max}}; }

nlohmann::json errorJson(const SweepError& e) {
  return {{"rmse", e.rmse},
          {"max_error", e.max_error},
          {"failing_share", e.failing_share},
          {"delta_e_mean", e.delta_e_mean},
          {"delta_e_p95", e.delta_e_p95},
          {"passes", e.passes}};
}

nlohmann::json settingsJson(const SweepSettings& settings) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : settings) out[name] = value;
  return out;
}

}  // namespace

void printSweep(const SweepResult& r, std::ostream& out) {
  out << "sweep of " << r.scene << " (" << r.kind << " scene), " << r.points.size() << " configurations x " << r.repeats
      << " interleaved rounds\n"
      << "error against the converged render: " << settingsText(r.converged) << " (" << fixed(r.converged_ms, 1)
      << " ms)\n";
  if (!r.held.empty()) out << "held: " << settingsText(r.held) << "\n";
  out << "machine: " << r.machine.cpu << ", " << r.machine.cores << " cores, " << r.machine.renderer << "; load "
      << fixed(r.machine.load_before, 2) << " before, " << fixed(r.machine.load_after, 2) << " after\n"
      << "times are the render's (drawing, shading, read-back): median [min-max] of " << r.repeats << "\n"
      << "  * on the frontier (less error than every faster configuration)   ~ beaten, but within the timing noise\n\n";
  std::size_t width = 13;
  for (const auto& p : r.points) width = std::max(width, p.label.size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %22s  %8s  %8s  %7s  %6s  %6s%s\n", int(width), "configuration",
                "wall ms median [range]", "CPU ms", "RMSE", "max", "fail%", "dE00", r.has_reference ? "  reference" : "");
  out << line;
  for (const auto& p : r.points) {
    if (!p.failure.empty()) {
      std::snprintf(line, sizeof line, "%-*s  %s\n", int(width), p.label.c_str(), p.failure.c_str());
      out << line;
      continue;
    }
    const std::string wall = fixed(p.wall_ms.median, 1) + " [" + fixed(p.wall_ms.min, 1) + "-" + fixed(p.wall_ms.max, 1) + "]";
    std::string reference;
    if (p.reference)
      reference = std::string("  ") + (p.reference->passes ? "passes" : "fails ") + " (RMSE " + fixed(p.reference->rmse, 2) + ")";
    std::snprintf(line, sizeof line, "%-*s  %22s  %8.1f  %8.3f  %7.0f  %6.2f  %6.2f%s %s\n", int(width),
                  p.label.c_str(), wall.c_str(), p.cpu_ms.median, p.converged.rmse, p.converged.max_error,
                  100 * p.converged.failing_share, p.converged.delta_e_mean, reference.c_str(),
                  p.frontier ? "*" : p.within_noise ? "~" : "");
    out << line;
  }
}

void writeSweep(const SweepResult& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  for (const auto& a : r.parameters) csv << a.name << ",";
  csv << "wall_ms_median,wall_ms_min,wall_ms_max,cpu_ms_median,cpu_ms_min,cpu_ms_max,rmse,max_error,failing_share,"
         "delta_e_mean,delta_e_p95,reference_rmse,reference_failing_share,reference_passes,frontier,within_noise,failure\n";
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : r.points) {
    for (const auto& s : p.settings) csv << quoted(s.second) << ",";
    nlohmann::json point = {{"label", p.label}, {"settings", settingsJson(p.settings)}};
    if (!p.failure.empty()) {
      csv << ",,,,,,,,,,,,,,false,false," << quoted(p.failure) << "\n";
      point["failure"] = p.failure;
      points.push_back(point);
      continue;
    }
    csv << p.wall_ms.median << "," << p.wall_ms.min << "," << p.wall_ms.max << "," << p.cpu_ms.median << ","
        << p.cpu_ms.min << "," << p.cpu_ms.max << "," << p.converged.rmse << "," << p.converged.max_error << ","
        << p.converged.failing_share << "," << p.converged.delta_e_mean << "," << p.converged.delta_e_p95 << ",";
    if (p.reference)
      csv << p.reference->rmse << "," << p.reference->failing_share << "," << (p.reference->passes ? "true" : "false");
    else
      csv << ",,";
    csv << "," << (p.frontier ? "true" : "false") << "," << (p.within_noise ? "true" : "false") << ",\n";
    point["wall_ms"] = intervalJson(p.wall_ms);
    point["wall_ms_samples"] = p.wall_samples;
    point["cpu_ms"] = intervalJson(p.cpu_ms);
    point["converged"] = errorJson(p.converged);
    point["reference"] = p.reference ? errorJson(*p.reference) : nlohmann::json();
    point["frontier"] = p.frontier;
    point["within_noise"] = p.within_noise;
    points.push_back(point);
  }
  nlohmann::json parameters = nlohmann::json::array();  // in the table's column order
  for (const auto& a : r.parameters) parameters.push_back({{"name", a.name}, {"values", a.values}});
  const nlohmann::json json = {
      {"scene", r.scene},
      {"kind", r.kind},
      {"parameters", parameters},
      {"held", settingsJson(r.held)},
      {"converged", {{"settings", settingsJson(r.converged)}, {"render_ms", r.converged_ms}}},
      {"repeats", r.repeats},
      {"machine",
       {{"cpu", r.machine.cpu},
        {"cores", r.machine.cores},
        {"renderer", r.machine.renderer},
        {"gl_version", r.machine.gl_version},
        {"load_before", r.machine.load_before},
        {"load_after", r.machine.load_after}}},
      {"points", points}};
  writeFileAtomically(dir / "sweep.csv", csv.str());
  writeFileAtomically(dir / "sweep.json", json.dump(2) + "\n");
  writeSweepPage(r, json, dir);
}

}  // namespace shadelab::grader

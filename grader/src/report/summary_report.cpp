// A Markdown summary of a grade run, for CI pages: GitHub's job summary
// ($GITHUB_STEP_SUMMARY) and GitHub Classroom's runs. Points per exercise, the
// tasks to fix first, and every scene that does not pass, with its reason.
#include "shadelab/grader/localise.h"
#include "shadelab/grader/report.h"

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace shadelab::grader {

namespace {

std::string points(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

// Table cells hold no pipe or line break.
std::string cell(std::string text) {
  for (char& c : text)
    if (c == '|' || c == '\n' || c == '\r') c = ' ';
  if (text.size() > 300) text = text.substr(0, 297) + "...";
  return text;
}

}  // namespace

std::string markdownSummary(const GradeRun& run) {
  struct Totals { int scenes = 0, passing = 0; double points = 0, max_points = 0; };
  std::map<std::string, Totals> exercises;
  for (const auto& s : run.scenes) {
    Totals& t = exercises[s.entry.exercise];
    ++t.scenes;
    t.passing += s.status == Status::Pass || s.status == Status::Warn;
    t.points += s.points;
    t.max_points += s.max_points;
  }
  std::map<std::string, std::pair<double, double>> units;
  for (const auto& g : run.unit_groups) {
    units[g.exercise].first += g.points;
    units[g.exercise].second += g.max_points;
  }
  std::ostringstream md;
  md << "## shadelab: " << points(run.points) << " / " << points(run.max_points) << " points\n\n"
     << "| exercise | scenes passing | scene points | unit-test points |\n|---|---|---|---|\n";
  for (const auto& [name, u] : units) exercises.try_emplace(name);
  for (const auto& [name, t] : exercises) {
    md << "| " << name << " | " << t.passing << " / " << t.scenes << " | " << points(t.points) << " / "
       << points(t.max_points) << " | ";
    if (const auto u = units.find(name); u != units.end()) md << points(u->second.first) << " / " << points(u->second.second);
    md << " |\n";
  }
  const auto tasks = tasksToFix(run);
  if (!tasks.empty()) {
    md << "\n**Fix first:**";
    for (std::size_t i = 0; i < tasks.size() && i < 5; ++i)
      md << (i ? "," : "") << " `" << tasks[i].first << "` (" << points(tasks[i].second) << " points)";
    md << "\n";
  }
  // The tasks still to write: what the not-implemented scenes and unit-test groups name.
  std::set<std::string> missing;
  for (const auto& s : run.scenes)
    if (const auto at = s.message.find(" is not implemented"); s.status == Status::NotImplemented && at != std::string::npos)
      missing.insert(s.message.substr(0, at));
  for (const auto& g : run.unit_groups)
    if (g.status == "not implemented") missing.insert(g.name);
  if (!missing.empty()) {
    md << "\n**Not implemented yet:**";
    bool first = true;
    for (const auto& task : missing) md << (first ? " `" : ", `") << task << "`", first = false;
    md << "\n";
  }
  bool header = false;
  for (const auto& s : run.scenes) {
    if (s.status == Status::Pass || s.status == Status::Warn) continue;
    if (!header) md << "\n| scene | status | points | why |\n|---|---|---|---|\n";
    header = true;
    md << "| " << s.entry.id() << " | " << toString(s.status) << " | " << points(s.points) << " / "
       << points(s.max_points) << " | " << cell(s.message) << " |\n";
  }
  if (!header && !run.scenes.empty()) md << "\nEvery scene passes.\n";
  return md.str();
}

}  // namespace shadelab::grader

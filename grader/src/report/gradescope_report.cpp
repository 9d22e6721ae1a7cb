// Gradescope's autograder results.json: one test per scene with its score, the
// reason in words, and held-out scenes visible only once grades are published.
// What students see before that (the summary) counts only the visible tests,
// and there is no top-level score: Gradescope adds up the tests' scores, and a
// total would reveal the held-out points.
#include "shadelab/grader/report.h"

#include <cstdio>

namespace shadelab::grader {

nlohmann::json gradescopeJson(const GradeRun& run) {
  nlohmann::json tests = nlohmann::json::array();
  int visible_scenes = 0, visible_passed = 0;
  double visible_points = 0, visible_max = 0;
  for (const auto& s : run.scenes) {
    const bool accepted = s.status == Status::Pass || s.status == Status::Warn;
    if (s.entry.visibility == Visibility::Public) {
      ++visible_scenes;
      visible_passed += accepted;
      visible_points += s.points;
      visible_max += s.max_points;
    }
    std::string output = std::string(toString(s.status)) + (s.message.empty() ? "" : ": " + s.message);
    if (!s.localisation.explanation.empty())
      output += "\n" + (s.localisation.look_at.empty() ? "" : "Look at " + s.localisation.look_at + ": ") +
                s.localisation.explanation;
    if (s.mistake) output += "\n" + describeMistake(*s.mistake);
    if (!s.term_summary.empty()) output += "\nTerm by term: " + s.term_summary;
    for (const auto& h : s.hints) output += "\nHint: " + h;
    if (!s.roles.tests.empty()) output += "\nThis scene tests: " + joinCalls(s.roles.tests);
    if (!s.roles.also_calls.empty()) output += "\nIt also calls: " + joinCalls(s.roles.also_calls);
    tests.push_back({{"name", s.entry.id() + (s.title.empty() ? "" : ": " + s.title)},
                     {"score", s.points},
                     {"max_score", s.max_points},
                     {"status", accepted ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", s.entry.visibility == Visibility::Public ? "visible" : "after_published"}});
  }
  for (const auto& g : run.unit_groups) {
    visible_points += g.points;
    visible_max += g.max_points;
    tests.push_back({{"name", "unit tests " + g.name}, {"score", g.points}, {"max_score", g.max_points},
                     {"status", g.status == "pass" ? "passed" : "failed"},
                     {"output", std::to_string(g.passed) + " of " + std::to_string(g.tests) + " tests pass" +
                                    (g.message.empty() ? "" : "\n" + g.message)},
                     {"visibility", "visible"}});
  }
  char summary[200];
  std::snprintf(summary, sizeof summary, "%d of %d visible scenes pass; %.2f of %.2f points in the visible tests.",
                visible_passed, visible_scenes, visible_points, visible_max);
  return {{"output", summary}, {"visibility", "visible"}, {"stdout_visibility", "hidden"}, {"tests", tests}};
}

}  // namespace shadelab::grader

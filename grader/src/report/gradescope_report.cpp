// Gradescope's autograder results.json: one test per scene with its score, the
// reason in words, and held-out scenes visible only once grades are published.
#include "shadelab/grader/report.h"

#include <cstdio>

namespace shadelab::grader {

nlohmann::json gradescopeJson(const GradeRun& run) {
  nlohmann::json tests = nlohmann::json::array();
  int passed = 0;
  for (const auto& s : run.scenes) {
    const bool accepted = s.status == Status::Pass || s.status == Status::Warn;
    passed += accepted;
    std::string output = std::string(toString(s.status)) + (s.message.empty() ? "" : ": " + s.message);
    if (!s.localisation.explanation.empty())
      output += "\n" + (s.localisation.look_at.empty() ? "" : "Look at " + s.localisation.look_at + ": ") +
                s.localisation.explanation;
    if (s.mistake) output += "\nLooks like a known mistake: " + s.mistake->mistake.summary + " " + s.mistake->mistake.hint;
    if (!s.roles.tests.empty()) output += "\nThis scene tests: " + joinCalls(s.roles.tests);
    if (!s.roles.also_calls.empty()) output += "\nIt also calls: " + joinCalls(s.roles.also_calls);
    tests.push_back({{"name", s.entry.id() + (s.title.empty() ? "" : ": " + s.title)},
                     {"score", s.points},
                     {"max_score", s.max_points},
                     {"status", accepted ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", s.entry.visibility == Visibility::Public ? "visible" : "after_published"}});
  }
  for (const auto& g : run.unit_groups)
    tests.push_back({{"name", "unit tests " + g.name}, {"score", g.points}, {"max_score", g.max_points},
                     {"status", g.status == "pass" ? "passed" : "failed"},
                     {"output", std::to_string(g.passed) + " of " + std::to_string(g.tests) + " tests pass" +
                                    (g.message.empty() ? "" : "\n" + g.message)},
                     {"visibility", "visible"}});
  char summary[160];
  std::snprintf(summary, sizeof summary, "%d of %zu scenes pass; %.2f of %.2f points.", passed, run.scenes.size(),
                run.points, run.max_points);
  return {{"score", run.points}, {"output", summary}, {"visibility", "visible"},
          {"stdout_visibility", "hidden"}, {"tests", tests}};
}

}  // namespace shadelab::grader

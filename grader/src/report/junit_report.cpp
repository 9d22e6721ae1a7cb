// JUnit XML for CI: one testsuite per exercise, one testcase per scene. A
// rendered scene that does not pass is a <failure>; a scene whose code broke
// (crash, timeout, error, out of memory) is an <error>.
#include "shadelab/grader/report.h"

#include "report/markup.h"

#include <cstdio>
#include <map>
#include <sstream>

namespace shadelab::grader {

namespace {

std::string xmlEscape(const std::string& text) { return detail::escapeMarkup(text); }

std::string seconds(double milliseconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", milliseconds / 1000);
  return text;
}

bool isError(Status s) {
  return s == Status::Error || s == Status::Crash || s == Status::Timeout || s == Status::OutOfMemory ||
         s == Status::CompileError || s == Status::MissingReference;
}
bool isFailure(Status s) { return s == Status::Fail || s == Status::NotImplemented; }
// A unit-test group's status, in the same two kinds.
bool isFailure(const UnitGroup& g) { return g.status == "fail" || g.status == "not implemented"; }
bool isError(const UnitGroup& g) { return g.status != "pass" && !isFailure(g); }

}  // namespace

std::string junitXml(const GradeRun& run) {
  std::map<std::string, std::vector<const SceneGrade*>> suites;
  int failures = 0, errors = 0;
  for (const auto& s : run.scenes) {
    suites[s.entry.exercise].push_back(&s);
    failures += isFailure(s.status);
    errors += isError(s.status);
  }
  int unit_failures = 0, unit_errors = 0;
  for (const auto& g : run.unit_groups) {
    unit_failures += isFailure(g);
    unit_errors += isError(g);
  }
  failures += unit_failures;
  errors += unit_errors;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"shadelab " << xmlEscape(run.implementation) << "\" tests=\""
      << run.scenes.size() + run.unit_groups.size()
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\"" << seconds(run.seconds * 1000)
      << "\">\n";
  for (const auto& [exercise, scenes] : suites) {
    int suite_failures = 0, suite_errors = 0;
    double ms = 0;
    for (const SceneGrade* s : scenes) {
      suite_failures += isFailure(s->status);
      suite_errors += isError(s->status);
      ms += s->render_ms;
    }
    xml << "  <testsuite name=\"" << xmlEscape(exercise) << "\" tests=\"" << scenes.size() << "\" failures=\""
        << suite_failures << "\" errors=\"" << suite_errors << "\" time=\"" << seconds(ms) << "\">\n";
    for (const SceneGrade* s : scenes) {
      xml << "    <testcase classname=\"shadelab." << xmlEscape(exercise) << "\" name=\"" << xmlEscape(s->entry.name)
          << "\" time=\"" << seconds(s->render_ms) << "\">\n";
      const std::string what = std::string(toString(s->status)) + ": " + s->message;
      if (isFailure(s->status))
        xml << "      <failure type=\"" << toString(s->status) << "\" message=\"" << xmlEscape(s->message) << "\">"
            << xmlEscape(what) << "</failure>\n";
      else if (isError(s->status))
        xml << "      <error type=\"" << toString(s->status) << "\" message=\"" << xmlEscape(s->message) << "\">"
            << xmlEscape(what) << "</error>\n";
      char points[64];
      std::snprintf(points, sizeof points, "%.2f/%.2f points", s->points, s->max_points);
      xml << "      <system-out>" << xmlEscape(std::string(points) + "; " + toString(s->status) +
                                             (s->message.empty() ? "" : ": " + s->message))
          << "</system-out>\n    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  if (!run.unit_groups.empty()) {
    // One testcase per group (the unit tests' own JUnit output has the details).
    xml << "  <testsuite name=\"unit tests\" tests=\"" << run.unit_groups.size() << "\" failures=\"" << unit_failures
        << "\" errors=\"" << unit_errors << "\">\n";
    for (const auto& g : run.unit_groups) {
      xml << "    <testcase classname=\"shadelab.unit." << xmlEscape(g.exercise) << "\" name=\"" << xmlEscape(g.name)
          << "\">\n";
      const char* kind = isFailure(g) ? "failure" : "error";
      if (g.status != "pass")
        xml << "      <" << kind << " type=\"" << xmlEscape(g.status) << "\" message=\"" << xmlEscape(g.message) << "\">"
            << g.passed << " of " << g.tests << " tests pass</" << kind << ">\n";
      xml << "    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

}  // namespace shadelab::grader

// Reads grading policy: a scene's "grading" and an exercise's grading.json,
// through the framework's JSON reader so errors point into the file.
#include "shadelab/grader/tolerance.h"

#include "shadelab/implementation.h"
#include "shadelab/json_reader.h"

#include <algorithm>

#include <system_error>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

double share(const JsonReader& r, const JsonNode& n) {
  return r.realIn(n, 0, 1, "[0, 1] (a share of the pixels)");
}

Tolerance parseTolerance(const JsonReader& r, const JsonNode& node, Tolerance tolerance) {
  r.expectObject(node, "{\"channel_threshold\": 2, \"max_failing_fraction\": 0.001, \"why\": \"...\"}");
  r.checkKeys(node, {"channel_threshold", "position_tolerance", "max_failing_fraction", "max_rmse",
                     "zero_credit_fraction", "delta_e", "why"});
  if (auto n = r.member(node, "channel_threshold")) tolerance.channel_threshold = r.integer(*n, 0, 255);
  if (auto n = r.member(node, "position_tolerance")) tolerance.position_tolerance = r.integer(*n, 0, 4);
  if (auto n = r.member(node, "max_failing_fraction")) tolerance.max_failing_fraction = share(r, *n);
  if (auto n = r.member(node, "zero_credit_fraction")) tolerance.zero_credit_fraction = share(r, *n);
  if (auto n = r.member(node, "max_rmse")) {
    tolerance.max_rmse = r.real(*n);
    if (!(tolerance.max_rmse > 0 && tolerance.max_rmse <= 255)) {
      r.fail(*n, n->path + " must be in (0, 255] (8-bit steps); got " + shown(**n));
    }
  }
  if (auto n = r.member(node, "why")) tolerance.why = r.string(*n);
  if (auto n = r.member(node, "delta_e")) {
    r.expectObject(*n, "{\"mean\": 3, \"p95\": 8} (CIEDE2000 over the object)");
    r.checkKeys(*n, {"mean", "p95"});
    DeltaEBound bound;
    for (auto [key, field] : {std::pair{"mean", &bound.mean}, {"p95", &bound.p95}}) {
      const auto value = r.member(*n, key);
      if (!value) r.fail(*n, n->path + " needs \"" + key + "\", e.g. {\"mean\": 3, \"p95\": 8}");
      *field = r.real(*value);
      if (!(*field > 0 && *field <= 100))
        r.fail(*value, value->path + " must be in (0, 100] (CIEDE2000); got " + shown(**value));
    }
    tolerance.delta_e = bound;
  }
  if (tolerance.zero_credit_fraction < tolerance.max_failing_fraction) {
    r.fail(node, r.name(node) + ": zero_credit_fraction (" + std::to_string(tolerance.zero_credit_fraction) +
                     ") must be at least max_failing_fraction (" +
                     std::to_string(tolerance.max_failing_fraction) +
                     "): partial credit falls from the second to the first");
  }
  return tolerance;
}

// One task name in "tests": a declared function's tag and name, "EX2.7 shade".
std::string taskName(const JsonReader& r, const JsonNode& node) {
  const std::string text = r.string(node);
  const std::vector<std::string> declared = declaredFunctions();
  if (std::find(declared.begin(), declared.end(), text) != declared.end()) return text;
  // The same exercise's names when the tag's exercise is recognisable, else all.
  const std::string prefix = text.substr(0, text.find('.') + 1);
  std::vector<std::string_view> known;
  for (const auto& name : declared)
    if (name.starts_with(prefix)) known.push_back(name);
  if (known.empty()) known.assign(declared.begin(), declared.end());
  std::string hint = suggestion(text, known);
  for (const auto& name : known)  // a bare tag: "EX2.7" for "EX2.7 shade"
    if (hint.empty() && name.starts_with(text + " ")) hint = " (did you mean " + inQuotes(name) + "?)";
  r.fail(node, "unknown task " + shown(*node) + " in " + r.name(node) + hint + "; the tasks are " + quotedList(known));
}

std::vector<std::string> taskNames(const JsonReader& r, const JsonNode& node) {
  r.expectArray(node, "an array of the tasks the scene grades, e.g. [\"EX2.7 shade\"]");
  std::vector<std::string> tasks;
  for (std::size_t i = 0; i < node->size(); ++i) {
    const JsonNode element = JsonReader::element(node, i);
    std::string task = taskName(r, element);
    if (std::find(tasks.begin(), tasks.end(), task) != tasks.end())
      r.fail(element, r.name(element) + ": " + inQuotes(task) + " is listed twice");
    tasks.push_back(std::move(task));
  }
  if (tasks.empty()) r.fail(node, r.name(node) + " is empty: name at least one task the scene grades");
  return tasks;
}

// {"points": > 0, "tolerance": {...}, "tests": ["EX2.7 shade"]}. Public or held-out is the scene's folder,
// not a key (grader/src/references/catalogue.cpp).
Grading parseGrading(const JsonReader& r, const JsonNode& node, Grading grading) {
  r.expectObject(node, "{\"points\": 2, \"tolerance\": {\"channel_threshold\": 2}}");
  r.checkKeys(node, {"points", "tolerance", "tests"});
  if (auto n = r.member(node, "points")) {
    grading.points = r.real(*n);
    if (!(grading.points > 0)) r.fail(*n, n->path + " must be > 0; got " + shown(**n));
  }
  if (auto t = r.member(node, "tolerance")) grading.tolerance = parseTolerance(r, *t, grading.tolerance);
  if (auto t = r.member(node, "tests")) grading.tests = taskNames(r, *t);
  return grading;
}

}  // namespace

fs::path gradingDefaultsFile(const fs::path& scene_file) {
  const fs::path exercise_dir = scene_file.parent_path().parent_path();
  return exercise_dir.parent_path().parent_path() / "exercises" / exercise_dir.filename() / "grading.json";
}

Grading loadGradingDefaults(const fs::path& file) {
  std::error_code error;
  if (!fs::exists(file, error)) return Grading{};
  const JsonReader r(JsonDocument::read(file, "grading defaults file"), "the grading defaults file");
  const JsonNode root = r.root();
  r.expectObject(root, "{\"grading\": {\"points\": 1, \"tolerance\": {\"channel_threshold\": 1}}}");
  r.checkNoDuplicateKeys();
  r.checkKeys(root, {"about", "grading"});
  if (auto n = r.member(root, "about")) (void)r.string(*n);
  if (auto n = r.member(root, "grading")) return parseGrading(r, *n, Grading{});
  return Grading{};
}

Grading sceneGrading(const Scene& scene) {
  const Grading defaults = loadGradingDefaults(gradingDefaultsFile(scene.file));
  if (!scene.grading) return defaults;
  const JsonReader r(scene.grading->document, "the scene");
  return parseGrading(r, r.node(*scene.grading), defaults);
}

CallRoles callRoles(const Grading& grading, const std::vector<std::string>& calls) {
  if (grading.tests.empty()) return {calls, {}};
  CallRoles roles{grading.tests, {}};
  for (const auto& call : calls)
    if (std::find(roles.tests.begin(), roles.tests.end(), call) == roles.tests.end()) roles.also_calls.push_back(call);
  return roles;
}

}  // namespace shadelab::grader

// Reads grading policy: a scene's "grading" and an exercise's grading.json,
// through the framework's JSON reader so errors point into the file.
#include "shadelab/grader/tolerance.h"

#include "shadelab/json_reader.h"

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
                     "zero_credit_fraction", "why"});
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
  if (tolerance.zero_credit_fraction < tolerance.max_failing_fraction) {
    r.fail(node, r.name(node) + ": zero_credit_fraction (" + std::to_string(tolerance.zero_credit_fraction) +
                     ") must be at least max_failing_fraction (" +
                     std::to_string(tolerance.max_failing_fraction) +
                     "): partial credit falls from the second to the first");
  }
  return tolerance;
}

// {"points": > 0, "tolerance": {...}}. Public or held-out is the scene's folder,
// not a key (grader/src/references/catalogue.cpp).
Grading parseGrading(const JsonReader& r, const JsonNode& node, Grading grading) {
  r.expectObject(node, "{\"points\": 2, \"tolerance\": {\"channel_threshold\": 2}}");
  r.checkKeys(node, {"points", "tolerance"});
  if (auto n = r.member(node, "points")) {
    grading.points = r.real(*n);
    if (!(grading.points > 0)) r.fail(*n, n->path + " must be > 0; got " + shown(**n));
  }
  if (auto t = r.member(node, "tolerance")) grading.tolerance = parseTolerance(r, *t, grading.tolerance);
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

}  // namespace shadelab::grader

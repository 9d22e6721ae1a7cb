// Framework internals: students need not read this.
// The scene schema's "grading" and the exercises' grading.json defaults
// (docs/grading.md).
#include <system_error>

#include "scene_reader.h"

namespace shadelab {
namespace detail {

namespace {

Tolerance parseTolerance(const JsonReader& r, const JsonNode& node, Tolerance tolerance) {
  r.expectObject(node, "{\"channel_threshold\": 2, \"max_failing_fraction\": 0.001, \"why\": \"...\"}");
  r.checkKeys(node, {"channel_threshold", "position_tolerance", "max_failing_fraction", "max_rmse",
                     "zero_credit_fraction", "why"});
  const auto share = [&](const JsonNode& n) {
    const double fraction = r.real(n);
    if (!(fraction >= 0 && fraction <= 1)) {
      r.fail(n, n.path + " must be in [0, 1] (a share of the pixels); got " + shown(*n));
    }
    return fraction;
  };
  if (auto n = r.member(node, "channel_threshold")) tolerance.channel_threshold = r.integer(*n, 0, 255);
  if (auto n = r.member(node, "position_tolerance")) tolerance.position_tolerance = r.integer(*n, 0, 4);
  if (auto n = r.member(node, "max_failing_fraction")) tolerance.max_failing_fraction = share(*n);
  if (auto n = r.member(node, "zero_credit_fraction")) tolerance.zero_credit_fraction = share(*n);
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

}  // namespace

Grading parseGrading(const JsonReader& r, const JsonNode& node, Grading grading, bool allow_visibility) {
  r.expectObject(node, "{\"points\": 2, \"tolerance\": {\"channel_threshold\": 2}}");
  if (allow_visibility) {
    r.checkKeys(node, {"points", "visibility", "tolerance"});
  } else {
    r.checkKeys(node, {"points", "tolerance"});
  }
  if (auto n = r.member(node, "points")) {
    grading.points = r.real(*n);
    if (!(grading.points > 0)) r.fail(*n, n->path + " must be > 0; got " + shown(**n));
  }
  if (auto n = r.member(node, "visibility")) {
    static constexpr EnumName<Visibility> kVisibilities[] = {{"public", Visibility::Public},
                                                             {"hidden", Visibility::Hidden}};
    grading.visibility = r.choice(*n, kVisibilities);
  }
  if (auto t = r.member(node, "tolerance")) grading.tolerance = parseTolerance(r, *t, grading.tolerance);
  return grading;
}

}  // namespace detail

namespace fs = std::filesystem;

fs::path gradingDefaultsFile(const fs::path& scene_file) {
  // <root>/{exercises|solutions}/NN_name/scenes/x.json -> <root>/exercises/NN_name/grading.json
  const fs::path exercise_dir = scene_file.parent_path().parent_path();
  return exercise_dir.parent_path().parent_path() / "exercises" / exercise_dir.filename() / "grading.json";
}

// An exercise's grading.json: {"about": "...", "grading": {"points": 1, "tolerance": {...}}}.
Grading loadGradingDefaults(const fs::path& file) {
  std::error_code error;
  if (!fs::exists(file, error)) return Grading{};
  const JsonReader r(JsonDocument::read(file, "grading defaults file"), "the grading defaults file");
  const JsonNode root = r.root();
  r.expectObject(root, "{\"grading\": {\"points\": 1, \"tolerance\": {\"channel_threshold\": 1}}}");
  r.checkKeys(root, {"about", "grading"});
  if (auto n = r.member(root, "about")) (void)r.string(*n);
  if (auto n = r.member(root, "grading")) return detail::parseGrading(r, *n, Grading{}, false);
  return Grading{};
}

}  // namespace shadelab

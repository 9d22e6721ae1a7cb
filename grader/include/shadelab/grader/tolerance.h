// Grading policy: how close a render must be to its reference and what a scene
// is worth (docs/grading.md). Each exercise's defaults live in
// exercises/NN_name/grading.json; a scene's "grading" overrides them field by
// field. The framework keeps that section as written (Scene::grading, with its
// place in the file); it is read here, with located errors.
#pragma once

#include "shadelab/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::grader {

// The built-in values are the shipped ones (every grading.json and docs/grading.md
// say the same; tests/grader/policy_test.cpp checks it): `shadelab compare`
// without --scene uses them.
// A perceptual bound (the materials practical, docs/grading.md "Looks"):
// CIEDE2000 between render and reference over the object's pixels.
struct DeltaEBound {
  double mean = 0, p95 = 0;
};

struct Tolerance {
  int channel_threshold = 1;           // max |actual - expected| per channel, in 8-bit steps
  int position_tolerance = 1;          // px: a pixel also matches one within +-N px, in both images (dEQP)
  double max_failing_fraction = 0;     // share of pixels allowed above the threshold
  double max_rmse = 3;                 // bound on the matched RMSE, 8-bit steps: a blank image cannot pass
  double zero_credit_fraction = 0.01;  // partial credit falls linearly to 0 at this failing share
  std::string why;                     // why this scene departs from its exercise's defaults
  // Set: the scene is compared by perceptual colour difference against this
  // bound instead of per channel (the fields above then play no part).
  std::optional<DeltaEBound> delta_e;
};

struct Grading {
  double points = 1;
  Tolerance tolerance;
  // The tasks the scene grades, as declared ("EX2.7 shade"): what it is
  // about. What else it calls it cannot do without (docs/grading.md, "What a
  // scene tests"). Empty: not stated, and everything it calls counts as tested.
  std::vector<std::string> tests;
};

// What a scene tests and what it also calls, split from the calls of a run
// (or of the reference): `tests` as stated, else every call; `also_calls` the
// calls that are not among them, in call order.
struct CallRoles {
  std::vector<std::string> tests, also_calls;
};
CallRoles callRoles(const Grading& grading, const std::vector<std::string>& calls);

// <root>/{exercises|solutions}/NN_name/scenes/x.json -> <root>/exercises/NN_name/grading.json:
// held-out scenes share their exercise's defaults.
std::filesystem::path gradingDefaultsFile(const std::filesystem::path& scene_file);

// An exercise's grading.json, {"about": "...", "grading": {"points": 1, "tolerance": {...}}};
// the built-in values when the file is absent. Throws SceneError (file:line:col).
Grading loadGradingDefaults(const std::filesystem::path& file);

// The scene's grading: its exercise's defaults, overridden by its "grading".
// Throws SceneError located in the scene file (or in grading.json).
Grading sceneGrading(const Scene& scene);

}  // namespace shadelab::grader

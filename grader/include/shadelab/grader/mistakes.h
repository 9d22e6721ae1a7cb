// Naming a failing render's likely mistake. solutions/mistakes.json lists the
// known student mistakes (each a variant of the reference solution with one
// bug, built as modules/shadelab_mistake_<Name>.so); `shadelab refs update`
// renders every scene with each of them and keeps the renders that fail the
// scene as refs/mistakes/<scene>.<Name>.png, stamped with the mistake's summary
// and hint. Grading compares a failing render with those images: the student
// kit has no solutions/, but it has the images.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::grader {

struct KnownMistake {
  std::string name;     // e.g. "NoNlGate"
  std::string summary;  // one sentence a student recognises
  std::string hint;     // where to look, with the task tag
  // The lighting terms (terms.h's names) the bug can change; none for a bug
  // outside lighting. Unknown (nullopt) for an image stamped before terms were.
  std::optional<std::vector<std::string>> terms;
};

// The catalogue in <root>/solutions/mistakes.json; empty when absent (student kit).
// Throws SceneError (file:line) when it is malformed.
std::vector<KnownMistake> loadMistakeCatalogue(const std::filesystem::path& root);

std::filesystem::path mistakesFolder(const SceneEntry& entry);
std::filesystem::path mistakeReference(const SceneEntry& entry, const std::string& mistake);
// The mistakes with a stored image for the scene (those that fail it), in name order.
std::vector<std::string> storedMistakes(const SceneEntry& entry);
// Image metadata keys the stored mistake renders carry.
ImageMetadata mistakeMetadata(const KnownMistake& mistake, const std::string& scene_id);

// A stored mistake image a failing render resembles.
struct MistakeCandidate {
  KnownMistake mistake;
  double failing_fraction = 0;  // of the render against the mistake's image
  // Close: within the scene's tolerance of the mistake's image, or failing at
  // most a quarter as many pixels as against the reference (and under 1%).
  bool close = false;
  // Nearer: its RMSE to the mistake's image is at most half its RMSE to the
  // reference (a variant of the bug that renders a little differently).
  bool nearer = false;
};

// Every stored mistake image of the scene the render is close or nearer to,
// best first. Names, summaries and hints come from `catalogue` where it has
// the mistake (instructor side), else from the image's own stamp (student kit).
std::vector<MistakeCandidate> mistakeCandidates(const Image& actual, const Comparison& against_reference,
                                                const SceneEntry& entry, const Tolerance& tolerance,
                                                const std::vector<KnownMistake>& catalogue);

// Another mistake that renders a scene the same, and a scene that tells the
// two apart ("" when no stored scene does).
struct LookAlike {
  KnownMistake mistake;
  std::string separating_scene;
};

// What a failing scene's report says about known mistakes (mistake_naming.h).
struct MistakeMatch {
  KnownMistake mistake;
  double failing_fraction = 0;       // of the render against the mistake's image
  std::vector<LookAlike> look_alikes;  // "looks like A or B"
};

// The report's sentence: "Looks like a known mistake: <summary> <hint>", or
// with look-alikes "Looks like one of these known mistakes: ...; <scene> tells them apart".
std::string describeMistake(const MistakeMatch& match);

}  // namespace shadelab::grader

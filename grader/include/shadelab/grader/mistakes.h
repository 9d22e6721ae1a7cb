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
};

// The catalogue in <root>/solutions/mistakes.json; empty when absent (student kit).
// Throws SceneError (file:line) when it is malformed.
std::vector<KnownMistake> loadMistakeCatalogue(const std::filesystem::path& root);

std::filesystem::path mistakesFolder(const SceneEntry& entry);
std::filesystem::path mistakeReference(const SceneEntry& entry, const std::string& mistake);
// Image metadata keys the stored mistake renders carry.
ImageMetadata mistakeMetadata(const KnownMistake& mistake, const std::string& scene_id);

struct MistakeMatch {
  KnownMistake mistake;
  double failing_fraction = 0;  // of the render against the mistake's image
};

// The stored mistake whose image the render matches best, if it is close
// enough: within the scene's tolerance, or failing at most a quarter as many
// pixels as against the reference (and under 1%). Nothing when none is.
std::optional<MistakeMatch> closestMistake(const Image& actual, const Comparison& against_reference,
                                           const SceneEntry& entry, const Tolerance& tolerance);

}  // namespace shadelab::grader

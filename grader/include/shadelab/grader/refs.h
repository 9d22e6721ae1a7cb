// Reference images: made from the solutions by one command, never by hand, and
// stamped with the renderer that made them. Three kinds, beside each scene's
// exercise:
//   refs/<scene>.png                   the reference the scene is graded against
//   refs/terms/<scene>.<term>.png      lit scenes: one lighting term alone (terms.h)
//   refs/mistakes/<scene>.<Name>.png   a known mistake's render, where it fails the scene (mistakes.h)
//   refs/envelopes/<scene>.png         where the scene is stiff, the slack per pixel (envelope.h)
// and refs/timings.json, the solutions' render time per scene (reference_timings.h).
#pragma once

#include "shadelab/grader/worker.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::grader {

struct RefsKinds {
  bool references = true, terms = true, mistakes = true, envelopes = true, timings = true;
};

struct RefsOptions {
  std::filesystem::path root;
  WorkerOptions workers;              // workers.module = the solutions module
  std::filesystem::path modules_dir;  // where shadelab_mistake_<Name>.so are
  std::vector<std::string> patterns;
  RefsKinds kinds;
  std::vector<std::string> mistakes;  // only these known mistakes (empty: all)
};

// Renders every selected scene (public and held-out) with the solutions (and
// with each known mistake) and writes the images. Returns the exit code (0 = all written).
int updateReferences(const RefsOptions& options, std::ostream& out);

// Renders again and compares with the stored images: bit-exact when the stored
// one was made by the same renderer, within the scene's tolerance when not (and
// says so). Mistake images are checked where they are stored. Returns 0 when
// every image agrees, 1 otherwise. Timings are only checked to exist for every scene.
int checkReferences(const RefsOptions& options, std::ostream& out);

}  // namespace shadelab::grader

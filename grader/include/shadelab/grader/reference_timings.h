// How long the reference solutions take to render each scene: measured by
// `shadelab refs update --only timings` (every scene rendered 5 times, one at a
// time, in interleaved rounds; the median and range) on the machine that made
// the references, and stored beside them as refs/timings.json. The grade
// report shows a student's render time beside it. Timings are not references:
// `refs check` only checks that every scene has one.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/timing.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace shadelab::grader {

using ReferenceTiming = Interval;  // milliseconds

struct ReferenceTimings {
  std::string machine;  // describeMachine() where they were measured
  int rounds = 0;
  std::map<std::string, ReferenceTiming> scenes;  // by scene name
};

// refs/timings.json beside the scene's reference image.
std::filesystem::path timingsFile(const SceneEntry& entry);

// Empty when the file is absent. Throws SceneError (file:line:col) when it is malformed.
ReferenceTimings loadReferenceTimings(const std::filesystem::path& file);
void saveReferenceTimings(const ReferenceTimings& timings, const std::filesystem::path& file);  // atomic

// The stored timing of one scene, if its file has one (files read once per process).
std::optional<ReferenceTiming> referenceTiming(const SceneEntry& entry, std::string* machine = nullptr);

}  // namespace shadelab::grader

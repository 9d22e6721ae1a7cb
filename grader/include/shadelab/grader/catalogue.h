// Where scenes and their reference images live, and what each scene needs.
//   exercises/NN_name/scenes/*.json  public scenes; refs in exercises/NN_name/refs/
//   solutions/NN_name/scenes/*.json  held-out scenes; refs in solutions/NN_name/refs/
// Adding a scene = adding a JSON file there and running `shadelab refs update`.
#pragma once

#include "shadelab/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader {

// Public scenes are graded on students' runs; held-out ones by instructors. The
// folder decides (exercises/ or solutions/), not a key in the scene.
enum class Visibility { Public, Hidden };

struct SceneEntry {
  std::filesystem::path file;
  std::filesystem::path reference;  // the PNG it is graded against
  std::string exercise, name;
  Visibility visibility = Visibility::Public;
  std::string id() const { return exercise + "/" + name; }
};

// All scene files under `root`, sorted by id. Held-out ones only if asked.
std::vector<SceneEntry> discoverScenes(const std::filesystem::path& root, bool include_held_out);

// Keeps the entries whose id, exercise or name matches one of the shell-style
// patterns (all entries when `patterns` is empty).
std::vector<SceneEntry> filterScenes(const std::vector<SceneEntry>& entries,
                                     const std::vector<std::string>& patterns);

// The functions the framework calls for a scene, with their tags, e.g.
// "EX1.1 drawParallelogram": recorded from the solutions' render by `refs
// update` in the reference's metadata (empty when there is no reference).
// A student's own run records its calls in WorkerResult::called.
std::vector<std::string> referenceCalls(const SceneEntry& entry);

// The metadata key, and the text form: "EX2.7 shade; EX2.10 normalMatrix".
inline constexpr const char* kCallsMetadataKey = "shadelab:calls";
std::string joinCalls(const std::vector<std::string>& calls);

}  // namespace shadelab::grader

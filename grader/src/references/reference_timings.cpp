#include "shadelab/grader/reference_timings.h"

#include "shadelab/atomic_file.h"
#include "shadelab/json_reader.h"

#include <cmath>
#include <mutex>

namespace shadelab::grader {

namespace fs = std::filesystem;

fs::path timingsFile(const SceneEntry& entry) { return entry.reference.parent_path() / "timings.json"; }

ReferenceTimings loadReferenceTimings(const fs::path& file) {
  ReferenceTimings t;
  std::error_code error;
  if (!fs::exists(file, error)) return t;
  const JsonReader r(JsonDocument::read(file, "reference timings file"), "the timings file");
  r.checkNoDuplicateKeys();
  const JsonNode root = r.root();
  r.expectObject(root, R"({"machine": "...", "rounds": 5, "scenes": {"name": {"median_ms": 1.0, ...}}})");
  r.checkKeys(root, {"about", "machine", "rounds", "scenes"});
  if (auto m = JsonReader::member(root, "machine")) t.machine = r.string(*m);
  if (auto n = JsonReader::member(root, "rounds")) t.rounds = r.integer(*n, 1, 1000);
  if (auto scenes = JsonReader::member(root, "scenes")) {
    r.expectObject(*scenes, R"({"name": {"median_ms": 1.0, "min_ms": 0.9, "max_ms": 1.2}})");
    for (const auto& [name, value] : (*scenes)->items()) {
      const JsonNode scene = *JsonReader::member(*scenes, name);
      r.expectObject(scene, R"({"median_ms": 1.0, "min_ms": 0.9, "max_ms": 1.2})");
      r.checkKeys(scene, {"median_ms", "min_ms", "max_ms"});
      ReferenceTiming timing;
      const auto ms = [&](const char* key) {
        const auto n = JsonReader::member(scene, key);
        if (!n) r.fail(scene, r.name(scene) + " needs \"" + key + "\" (milliseconds)");
        return r.realIn(*n, 0, 1e7, "[0, 1e7] milliseconds");
      };
      timing.median = ms("median_ms");
      timing.min = ms("min_ms");
      timing.max = ms("max_ms");
      t.scenes[name] = timing;
    }
  }
  return t;
}

void saveReferenceTimings(const ReferenceTimings& t, const fs::path& file) {
  const auto ms = [](double v) { return std::round(v * 100) / 100; };  // 10 us: far below the noise
  nlohmann::ordered_json scenes = nlohmann::ordered_json::object();
  for (const auto& [name, timing] : t.scenes)
    scenes[name] = {{"median_ms", ms(timing.median)}, {"min_ms", ms(timing.min)}, {"max_ms", ms(timing.max)}};
  const nlohmann::ordered_json json = {
      {"about", "How long the reference solutions took to render each scene (median and range of the rounds), "
                "made by `shadelab refs update --only timings`. Timings depend on the machine: compare with care."},
      {"machine", t.machine},
      {"rounds", t.rounds},
      {"scenes", scenes}};
  fs::create_directories(file.parent_path());
  writeFileAtomically(file, json.dump(2) + "\n");
}

std::optional<ReferenceTiming> referenceTiming(const SceneEntry& entry, std::string* machine) {
  static std::mutex mutex;
  static std::map<fs::path, ReferenceTimings> cache;
  const std::lock_guard lock(mutex);
  const fs::path file = timingsFile(entry);
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, loadReferenceTimings(file)).first;
  const auto scene = it->second.scenes.find(entry.name);
  if (scene == it->second.scenes.end()) return std::nullopt;
  if (machine) *machine = it->second.machine;
  return scene->second;
}

}  // namespace shadelab::grader

#include "shadelab/grader/catalogue.h"

#include "shadelab/image.h"

#include <fnmatch.h>

#include <algorithm>
#include <set>
#include <system_error>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {
void collect(const fs::path& tree, Visibility visibility, std::vector<SceneEntry>& out) {
  if (!fs::is_directory(tree)) return;
  for (const auto& exercise : fs::directory_iterator(tree)) {
    const fs::path scenes = exercise.path() / "scenes";
    if (!fs::is_directory(scenes)) continue;
    for (const auto& file : fs::directory_iterator(scenes)) {
      if (file.path().extension() != ".json") continue;
      SceneEntry e;
      e.file = file.path();
      e.exercise = exercise.path().filename().string();
      e.name = file.path().stem().string();
      e.reference = exercise.path() / "refs" / (e.name + ".png");
      e.visibility = visibility;
      out.push_back(std::move(e));
    }
  }
}
}  // namespace

std::vector<SceneEntry> discoverScenes(const fs::path& root, bool include_held_out) {
  std::vector<SceneEntry> entries;
  collect(root / "exercises", Visibility::Public, entries);
  if (include_held_out) collect(root / "solutions", Visibility::Hidden, entries);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.id() < b.id(); });
  return entries;
}

std::vector<SceneEntry> filterScenes(const std::vector<SceneEntry>& entries,
                                     const std::vector<std::string>& patterns) {
  if (patterns.empty()) return entries;
  std::vector<SceneEntry> kept;
  for (const auto& e : entries)
    for (const auto& p : patterns)
      if (fnmatch(p.c_str(), e.id().c_str(), 0) == 0 || fnmatch(p.c_str(), e.name.c_str(), 0) == 0 ||
          fnmatch(p.c_str(), e.exercise.c_str(), 0) == 0) {
        kept.push_back(e);
        break;
      }
  return kept;
}

std::string joinCalls(const std::vector<std::string>& calls) {
  std::string text;
  for (const auto& c : calls) text += (text.empty() ? "" : "; ") + c;
  return text;
}

std::vector<std::string> referenceCalls(const SceneEntry& entry) {
  std::vector<std::string> calls;
  std::error_code error;
  if (!fs::is_regular_file(entry.reference, error)) return calls;
  ImageMetadata metadata;
  try {
    metadata = readImageMetadata(entry.reference);
  } catch (const std::exception&) {
    return calls;
  }
  const auto it = metadata.find(kCallsMetadataKey);
  if (it == metadata.end()) return calls;
  for (std::size_t start = 0; start < it->second.size();) {
    const std::size_t end = std::min(it->second.find("; ", start), it->second.size());
    calls.push_back(it->second.substr(start, end - start));
    start = end + 2;
  }
  return calls;
}

}  // namespace shadelab::grader

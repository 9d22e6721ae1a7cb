#include "shadelab/grader/lookalikes.h"

#include "shadelab/grader/compare.h"
#include "shadelab/grader/mistakes.h"
#include "shadelab/grader/tolerance.h"

#include <map>
#include <ostream>

namespace shadelab::grader {

namespace fs = std::filesystem;

std::string sceneTellingApart(const std::string& a, const std::string& b, const std::vector<SceneEntry>& entries) {
  for (Visibility v : {Visibility::Public, Visibility::Hidden})
    for (const auto& e : entries)
      if (e.visibility == v && fs::exists(mistakeReference(e, a)) != fs::exists(mistakeReference(e, b))) return e.id();
  // Both fail the same scenes: one where they fail it differently.
  for (Visibility v : {Visibility::Public, Visibility::Hidden})
    for (const auto& e : entries)
      if (e.visibility == v && fs::exists(mistakeReference(e, a)) && fs::exists(mistakeReference(e, b)) &&
          !compareImages(readImage(mistakeReference(e, a)), readImage(mistakeReference(e, b)),
                         sceneGrading(loadScene(e.file)).tolerance)
               .passed)
        return e.id();
  return "";
}

std::vector<LookAlikePair> findLookAlikes(const fs::path& root) {
  const std::vector<SceneEntry> entries = discoverScenes(root, /*include_held_out=*/true);
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> alike;
  for (const auto& e : entries) {
    const std::vector<std::string> names = storedMistakes(e);
    if (names.size() < 2) continue;
    const Tolerance tolerance = sceneGrading(loadScene(e.file)).tolerance;
    std::vector<Image> images;
    for (const auto& n : names) images.push_back(readImage(mistakeReference(e, n)));
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = i + 1; j < names.size(); ++j)
        if (compareImages(images[i], images[j], tolerance).passed) alike[{names[i], names[j]}].push_back(e.id());
  }
  std::vector<LookAlikePair> pairs;
  for (const auto& [names, scenes] : alike)
    pairs.push_back({names.first, names.second, scenes, sceneTellingApart(names.first, names.second, entries)});
  return pairs;
}

int printLookAlikes(const fs::path& root, std::ostream& out) {
  out << "| Mistakes | Render the same on | Told apart by |\n|---|---|---|\n";
  for (const auto& p : findLookAlikes(root)) {
    out << "| `" << p.a << "`, `" << p.b << "` | ";
    for (std::size_t i = 0; i < p.alike_on.size(); ++i) out << (i ? ", " : "") << "`" << p.alike_on[i] << "`";
    out << " | " << (p.told_apart_by.empty() ? "none" : "`" + p.told_apart_by + "`") << " |\n";
  }
  return 0;
}

}  // namespace shadelab::grader

#include "shadelab/grader/mistakes.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {
constexpr const char* kNameKey = "shadelab:mistake";
constexpr const char* kSummaryKey = "shadelab:mistake_summary";
constexpr const char* kHintKey = "shadelab:mistake_hint";
}  // namespace

std::vector<KnownMistake> loadMistakeCatalogue(const fs::path& root) {
  const fs::path file = root / "solutions" / "mistakes.json";
  std::vector<KnownMistake> catalogue;
  std::ifstream in(file);
  if (!in) return catalogue;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError(file, 0, 0, std::string("invalid JSON: ") + e.what());
  }
  if (!json.is_object()) throw SceneError(file, 1, 1, "expected {\"Name\": {\"summary\": ..., \"hint\": ...}, ...}");
  for (const auto& [name, entry] : json.items()) {
    if (!entry.is_object() || !entry.contains("summary") || !entry["summary"].is_string() ||
        !entry.contains("hint") || !entry["hint"].is_string())
      throw SceneError(file, 0, 0, name + ": expected {\"summary\": \"...\", \"hint\": \"...\"}");
    catalogue.push_back({name, entry["summary"], entry["hint"]});
  }
  return catalogue;
}

fs::path mistakesFolder(const SceneEntry& entry) { return entry.reference.parent_path() / "mistakes"; }

fs::path mistakeReference(const SceneEntry& entry, const std::string& mistake) {
  return mistakesFolder(entry) / (entry.name + "." + mistake + ".png");
}

ImageMetadata mistakeMetadata(const KnownMistake& mistake, const std::string& scene_id) {
  return {{kNameKey, mistake.name}, {kSummaryKey, mistake.summary}, {kHintKey, mistake.hint},
          {"shadelab:scene", scene_id}};
}

std::optional<MistakeMatch> closestMistake(const Image& actual, const Comparison& against_reference,
                                           const SceneEntry& entry, const Tolerance& tolerance) {
  std::error_code error;
  if (!fs::is_directory(mistakesFolder(entry), error)) return std::nullopt;
  std::optional<MistakeMatch> best;
  const std::string prefix = entry.name + ".";
  for (const auto& file : fs::directory_iterator(mistakesFolder(entry), error)) {
    const std::string stem = file.path().stem().string();
    if (file.path().extension() != ".png" || stem.rfind(prefix, 0) != 0) continue;
    if (stem.find('.', prefix.size()) != std::string::npos) continue;  // another scene's name with a dot
    const Comparison c = compareImages(actual, readImage(file.path()), tolerance);
    const bool close = c.passed || (c.failing_fraction <= 0.25 * against_reference.failing_fraction &&
                                    c.failing_fraction < 0.01);
    if (!close || (best && best->failing_fraction <= c.failing_fraction)) continue;
    const ImageMetadata meta = readImageMetadata(file.path());
    const auto get = [&](const char* key, const std::string& fallback) {
      const auto it = meta.find(key);
      return it == meta.end() ? fallback : it->second;
    };
    best = MistakeMatch{{get(kNameKey, stem.substr(prefix.size())), get(kSummaryKey, ""), get(kHintKey, "")},
                        c.failing_fraction};
  }
  return best;
}

}  // namespace shadelab::grader

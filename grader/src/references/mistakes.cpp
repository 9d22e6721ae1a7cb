#include "shadelab/grader/mistakes.h"

#include "shadelab/grader/terms.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {
constexpr const char* kNameKey = "shadelab:mistake";
constexpr const char* kSummaryKey = "shadelab:mistake_summary";
constexpr const char* kHintKey = "shadelab:mistake_hint";
constexpr const char* kTermsKey = "shadelab:mistake_terms";  // comma-separated; "" = none

// Close: at most this share of the failing pixels against the reference, and under 1%.
constexpr double kCloseFailingShare = 0.25;
// Nearer: at most this share of the RMSE against the reference. A judgement
// (docs/mistakes.md, "Naming a mistake"): lower names fewer variants, higher
// risks naming a different bug of the same function that moves the image the same way.
constexpr double kNearerRmseShare = 0.5;

bool isTermName(const std::string& name) {
  return std::any_of(kTerms.begin(), kTerms.end(), [&](Term t) { return name == toString(t); });
}

std::string joinTerms(const std::vector<std::string>& terms) {
  std::string text;
  for (const auto& t : terms) text += (text.empty() ? "" : ",") + t;
  return text;
}

std::vector<std::string> splitTerms(const std::string& text) {
  std::vector<std::string> terms;
  std::stringstream in(text);
  for (std::string t; std::getline(in, t, ',');)
    if (!t.empty()) terms.push_back(t);
  return terms;
}

// The mistake a stored image shows: the catalogue's entry when it has one
// (instructor side), else the image's stamp (the kit), read only then.
KnownMistake stampedMistake(const fs::path& image, const std::string& name, const std::vector<KnownMistake>& catalogue) {
  const auto known = std::find_if(catalogue.begin(), catalogue.end(), [&](const KnownMistake& m) { return m.name == name; });
  if (known != catalogue.end()) return *known;
  const ImageMetadata meta = readImageMetadata(image);
  const auto get = [&](const char* key) -> std::optional<std::string> {
    const auto it = meta.find(key);
    return it == meta.end() ? std::nullopt : std::optional(it->second);
  };
  KnownMistake m{get(kNameKey).value_or(name), get(kSummaryKey).value_or(""), get(kHintKey).value_or(""), std::nullopt};
  if (const auto terms = get(kTermsKey)) m.terms = splitTerms(*terms);
  return m;
}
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
  const char* expected =
      "expected {\"summary\": \"...\", \"hint\": \"... (EXn.m) ...\", \"terms\": [the lighting terms it can change, of "
      "\"emission\", \"ambient\", \"diffuse\", \"specular\"; [] for a bug outside lighting]}";
  if (!json.is_object()) throw SceneError(file, 1, 1, std::string("expected {\"Name\": {...}, ...}: ") + expected);
  for (const auto& [name, entry] : json.items()) {
    if (!entry.is_object() || !entry.contains("summary") || !entry["summary"].is_string() ||
        !entry.contains("hint") || !entry["hint"].is_string() || !entry.contains("terms") || !entry["terms"].is_array())
      throw SceneError(file, 0, 0, name + ": " + expected);
    std::vector<std::string> terms;
    for (const auto& t : entry["terms"]) {
      if (!t.is_string() || !isTermName(t))
        throw SceneError(file, 0, 0, name + ": \"terms\" has " + t.dump() + "; " + expected);
      terms.push_back(t);
    }
    catalogue.push_back({name, entry["summary"], entry["hint"], terms});
  }
  return catalogue;
}

fs::path mistakesFolder(const SceneEntry& entry) { return entry.reference.parent_path() / "mistakes"; }

fs::path mistakeReference(const SceneEntry& entry, const std::string& mistake) {
  return mistakesFolder(entry) / (entry.name + "." + mistake + ".png");
}

ImageMetadata mistakeMetadata(const KnownMistake& mistake, const std::string& scene_id) {
  ImageMetadata meta{{kNameKey, mistake.name}, {kSummaryKey, mistake.summary}, {kHintKey, mistake.hint},
                     {"shadelab:scene", scene_id}};
  if (mistake.terms) meta[kTermsKey] = joinTerms(*mistake.terms);
  return meta;
}

std::vector<std::string> storedMistakes(const SceneEntry& entry) {
  std::vector<std::string> names;
  std::error_code error;
  const std::string prefix = entry.name + ".";
  for (const auto& file : fs::directory_iterator(mistakesFolder(entry), error)) {
    const std::string stem = file.path().stem().string();
    if (file.path().extension() != ".png" || stem.rfind(prefix, 0) != 0) continue;
    if (stem.find('.', prefix.size()) != std::string::npos) continue;  // another scene's name with a dot
    names.push_back(stem.substr(prefix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<MistakeCandidate> mistakeCandidates(const Image& actual, const Comparison& against_reference,
                                                const SceneEntry& entry, const Tolerance& tolerance,
                                                const std::vector<KnownMistake>& catalogue) {
  std::vector<MistakeCandidate> found;
  for (const std::string& name : storedMistakes(entry)) {
    const fs::path file = mistakeReference(entry, name);
    const Comparison c = compareImages(actual, readImage(file), tolerance);
    const bool close = c.passed || (c.failing_fraction <= kCloseFailingShare * against_reference.failing_fraction &&
                                    c.failing_fraction < 0.01);
    const bool nearer = c.same_size && c.rmse <= kNearerRmseShare * against_reference.rmse;
    if (!close && !nearer) continue;
    found.push_back({stampedMistake(file, name, catalogue), c.failing_fraction, close, nearer});
  }
  std::sort(found.begin(), found.end(), [](const MistakeCandidate& a, const MistakeCandidate& b) {
    if (a.close != b.close) return a.close;
    if (a.failing_fraction != b.failing_fraction) return a.failing_fraction < b.failing_fraction;
    return a.mistake.name < b.mistake.name;
  });
  return found;
}

std::string describeMistake(const MistakeMatch& match) {
  if (match.look_alikes.empty())
    return "Looks like a known mistake: " + match.mistake.summary + " " + match.mistake.hint;
  std::string text = "Looks like one of these known mistakes, which render this scene the same: " +
                     match.mistake.summary + " " + match.mistake.hint;
  for (const auto& other : match.look_alikes)
    text += " Or: " + other.mistake.summary + " " + other.mistake.hint +
            (other.separating_scene.empty() ? " (no scene tells these two apart)"
                                            : " (the scene " + other.separating_scene + " tells these two apart)");
  return text;
}

}  // namespace shadelab::grader

// Consistent or silent (shadelab/grader/mistake_naming.h).
#include "shadelab/grader/mistake_naming.h"

#include "shadelab/grader/localise.h"
#include "shadelab/grader/lookalikes.h"
#include "shadelab/grader/terms.h"

#include <algorithm>
#include <map>
#include <set>

namespace shadelab::grader {


namespace {

// Whether a mistake fails a scene: `refs update` keeps its image only there.
class StoredImages {
 public:
  bool fails(const SceneEntry& entry, const std::string& mistake) {
    auto it = stored_.find(entry.id());
    if (it == stored_.end()) {
      const std::vector<std::string> names = storedMistakes(entry);
      it = stored_.emplace(entry.id(), std::set<std::string>(names.begin(), names.end())).first;
    }
    return it->second.count(mistake) > 0;
  }

 private:
  std::map<std::string, std::set<std::string>> stored_;  // per scene id
};

bool passed(Status s) { return s == Status::Pass || s == Status::Warn; }

const MistakeCandidate* candidate(const SceneGrade& g, const std::string& mistake) {
  for (const auto& c : g.mistake_candidates)
    if (c.mistake.name == mistake) return &c;
  return nullptr;
}

bool contains(const std::set<std::size_t>& big, const std::set<std::size_t>& small) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

// What a mistake explains over the run: the failing scenes it accounts for,
// and those of them where the code's image is close to its image.
struct Explanation {
  std::set<std::size_t> scenes, close;
  // At least as much on both counts, and more on one: the better explanation.
  bool betterThan(const Explanation& o) const {
    return contains(scenes, o.scenes) && contains(close, o.close) &&
           (scenes.size() > o.scenes.size() || close.size() > o.close.size());
  }
};

// What a mistake explains, or nothing when the code's results contradict it:
// it would fail a scene this code passes, or a scene this code fails differently.
std::optional<Explanation> explained(const std::string& mistake, const std::vector<SceneGrade>& grades,
                                     StoredImages& stored) {
  Explanation e;
  for (std::size_t i = 0; i < grades.size(); ++i) {
    if (!stored.fails(grades[i].entry, mistake)) continue;
    if (passed(grades[i].status)) return std::nullopt;
    if (grades[i].status != Status::Fail) continue;  // it did not render: no evidence either way
    const MistakeCandidate* c = candidate(grades[i], mistake);
    if (!c) return std::nullopt;
    e.scenes.insert(i);
    if (c->close) e.close.insert(i);
  }
  if (e.scenes.empty()) return std::nullopt;
  return e;
}

// The term breakdown's wrong terms are all ones the mistake can change.
bool termsAgree(const SceneGrade& g, const KnownMistake& m) {
  if (!m.terms) return true;  // an old stamp: unknown
  return std::all_of(g.terms.begin(), g.terms.end(), [&](const TermCheck& t) {
    return !t.rendered || t.matches ||
           std::find(m.terms->begin(), m.terms->end(), toString(t.term)) != m.terms->end();
  });
}

bool sameImage(const SceneGrade& g, const std::string& a, const std::string& b) {
  return compareImages(readImage(mistakeReference(g.entry, a)), readImage(mistakeReference(g.entry, b)), g.tolerance).passed;
}

}  // namespace

void nameMistakes(std::vector<SceneGrade>& grades, const std::vector<SceneEntry>& stored_entries, bool unit_tests_ran) {
  StoredImages stored;
  std::map<std::string, std::optional<Explanation>> evidence;  // per mistake, over the whole run
  const auto explains = [&](const std::string& m) -> const std::optional<Explanation>& {
    auto it = evidence.find(m);
    if (it == evidence.end()) it = evidence.emplace(m, explained(m, grades, stored)).first;
    return it->second;
  };
  for (SceneGrade& g : grades) {
    g.mistake.reset();
    if (g.status != Status::Fail) continue;
    std::vector<const MistakeCandidate*> options;  // best first, as the candidates are
    for (const auto& c : g.mistake_candidates)
      if (explains(c.mistake.name) && termsAgree(g, c.mistake) &&
          mistakeAgreesWithLocalisation(g, c.mistake, unit_tests_ran))
        options.push_back(&c);
    if (options.empty()) continue;
    // The best image and the options whose image here is the same; of those,
    // one that explains more of the run, or more of it closely, is the better explanation.
    std::vector<const MistakeCandidate*> alike{options.front()}, kept;
    for (std::size_t k = 1; k < options.size(); ++k)
      if (sameImage(g, options.front()->mistake.name, options[k]->mistake.name)) alike.push_back(options[k]);
    for (const MistakeCandidate* a : alike)
      if (std::none_of(alike.begin(), alike.end(), [&](const MistakeCandidate* b) {
            return explains(b->mistake.name)->betterThan(*explains(a->mistake.name));
          }))
        kept.push_back(a);
    MistakeMatch match{kept.front()->mistake, kept.front()->failing_fraction, {}};
    for (std::size_t k = 1; k < kept.size(); ++k)
      match.look_alikes.push_back(
          {kept[k]->mistake, sceneTellingApart(kept.front()->mistake.name, kept[k]->mistake.name, stored_entries)});
    g.mistake = std::move(match);
  }
}

}  // namespace shadelab::grader

// Fault localisation by substitution, with the unit tests as a second witness
// (shadelab/grader/localise.h).
#include "shadelab/grader/localise.h"

#include "shadelab/grader/envelope.h"
#include "shadelab/implementation.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>

namespace shadelab::grader {

namespace {

// A pair is tried only for scenes that called at most this many functions (15 pairs).
constexpr std::size_t kMaxCallsForPairs = 6;

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// Each failing scene's reference and envelope, read once for all its renders.
class Expected {
 public:
  explicit Expected(const std::vector<SceneGrade>& grades) : grades_(grades) {}
  const std::pair<Image, Image>& of(std::size_t i) {
    auto it = loaded_.find(i);
    if (it == loaded_.end())
      it = loaded_.emplace(i, std::pair(readImage(grades_[i].entry.reference), loadEnvelope(grades_[i].entry))).first;
    return it->second;
  }

 private:
  const std::vector<SceneGrade>& grades_;
  std::map<std::size_t, std::pair<Image, Image>> loaded_;
};

// One substitution to try: scene `scene` rendered with `replaced` taken from the reference.
struct Trial {
  std::size_t scene;
  std::vector<std::string> replaced;
};

// Renders every trial in one run of the workers (one sandbox and one set of
// engines for all, not one per function), and says which made their scene
// pass. Only pass or fail is kept: the image and message are the student's
// code's to shape.
std::vector<bool> tryAll(const std::vector<SceneGrade>& grades, const std::vector<Scene>& scenes, Expected& expected,
                         const std::vector<Trial>& trials, const GradeOptions& options) {
  std::vector<bool> fixed(trials.size(), false);
  if (trials.empty()) return fixed;
  std::vector<const Scene*> batch;
  WorkerOptions workers = options.workers;
  workers.donor = options.reference_module;
  for (const Trial& t : trials) {
    batch.push_back(&scenes[t.scene]);
    workers.substitutions.push_back(t.replaced);
  }
  const auto results = renderInWorkers(batch, workers);
  for (std::size_t k = 0; k < trials.size(); ++k) {
    if (results[k].outcome != Outcome::Rendered) continue;
    const auto& [reference, envelope] = expected.of(trials[k].scene);
    fixed[k] = compareImages(results[k].render.image, reference, grades[trials[k].scene].tolerance, envelope).passed;
  }
  return fixed;
}

int substitute(std::vector<SceneGrade>& grades, const std::vector<Scene>& scenes,
               const std::vector<std::size_t>& failing, const GradeOptions& options) {
  Expected expected(grades);
  // A scene that called one function only: replacing it replaces all the
  // student code the scene runs, so the answer is known without a render.
  for (std::size_t i : failing)
    if (grades[i].functions.size() == 1) grades[i].localisation.fixed_by = grades[i].functions;
  // Every function each other failing scene called, in the declarations' order.
  std::vector<Trial> singles;
  for (const std::string& f : declaredFunctions())
    for (std::size_t i : failing)
      if (grades[i].functions.size() > 1 && contains(grades[i].functions, f)) singles.push_back({i, {f}});
  const std::vector<bool> single_fixed = tryAll(grades, scenes, expected, singles, options);
  for (std::size_t k = 0; k < singles.size(); ++k)
    if (single_fixed[k]) grades[singles[k].scene].localisation.fixed_by.push_back(singles[k].replaced.front());
  // Pairs, for the scenes no single replacement fixed; the first pair (in
  // name order) that fixes a scene is the one it reports.
  std::vector<Trial> pairs;
  for (std::size_t i : failing) {
    const auto& calls = grades[i].functions;
    if (!grades[i].localisation.fixed_by.empty() || calls.size() < 2 || calls.size() > kMaxCallsForPairs) continue;
    std::vector<std::vector<std::string>> named;
    for (std::size_t a = 0; a < calls.size(); ++a)
      for (std::size_t b = a + 1; b < calls.size(); ++b) named.push_back({calls[a], calls[b]});
    std::sort(named.begin(), named.end());
    for (auto& pair : named) pairs.push_back({i, std::move(pair)});
  }
  const std::vector<bool> pair_fixed = tryAll(grades, scenes, expected, pairs, options);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    auto& fixed_by = grades[pairs[k].scene].localisation.fixed_by;
    if (pair_fixed[k] && fixed_by.empty()) fixed_by = pairs[k].replaced;
  }
  for (std::size_t i : failing) grades[i].localisation.substitution_tried = true;
  return static_cast<int>(singles.size() + pairs.size());
}

std::string joined(const std::vector<std::string>& names, const char* last) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return text;
}

// The task to look at and the sentence that says why. A failing unit test of
// one of the scene's tasks is the most specific witness: substitution can only
// replace what the framework calls (shade), not what that calls (lambert). A
// task the framework called whose replacement did not fix the scene is not it.
void conclude(Localisation& l, const std::vector<std::string>& called) {
  const bool by_substitution = !l.fixed_by.empty();
  if (by_substitution)
    std::erase_if(l.failing_units, [&](const std::string& u) { return contains(called, u) && !contains(l.fixed_by, u); });
  if (!l.failing_units.empty()) l.look_at = l.failing_units.front();
  else if (by_substitution) l.look_at = l.fixed_by.front();
  if (by_substitution)
    l.explanation = "passes when your " + joined(l.fixed_by, " and ") + (l.fixed_by.size() > 1 ? " are" : " is") +
                    " replaced by the reference's: the bug is there, or in what " +
                    (l.fixed_by.size() > 1 ? "they call" : "it calls");
  else if (l.substitution_tried)
    l.explanation = "no single function (or pair) replaced by the reference's makes it pass";
  if (!l.failing_units.empty())
    l.explanation += std::string(l.explanation.empty() ? "" : "; ") + "the unit tests of " +
                     joined(l.failing_units, " and ") + " fail: look there first";
}

}  // namespace

int localiseFailures(std::vector<SceneGrade>& grades, const std::vector<Scene>& scenes,
                     const std::vector<UnitGroup>& unit_groups, const GradeOptions& options) {
  std::vector<std::size_t> failing;
  for (std::size_t i = 0; i < grades.size(); ++i)
    if (grades[i].status == Status::Fail) failing.push_back(i);
  const int renders = options.reference_module.empty() ? 0 : substitute(grades, scenes, failing, options);
  std::set<std::string> failing_units;
  for (const UnitGroup& u : unit_groups)
    if (u.status != "pass") failing_units.insert(u.name);
  for (std::size_t i : failing) {
    Localisation& l = grades[i].localisation;
    // The scene's tasks, helpers included, as the reference's render called them.
    for (const std::string& task : referenceCalls(grades[i].entry))
      if (failing_units.count(task)) l.failing_units.push_back(task);
    conclude(l, grades[i].functions);
  }
  return renders;
}

bool mistakeAgreesWithLocalisation(const SceneGrade& g, const KnownMistake& mistake, bool unit_tests_ran) {
  const Localisation& l = g.localisation;
  if (l.fixed_by.empty() && l.failing_units.empty()) return true;  // nothing to contradict it
  // A failing unit test is the sharpest witness: then only the task to look at.
  std::set<std::string> suspects;
  if (!l.failing_units.empty()) suspects.insert(l.look_at);
  else suspects.insert(l.fixed_by.begin(), l.fixed_by.end());
  if (!unit_tests_ran && !l.fixed_by.empty())  // what the replaced functions may call
    for (const std::string& task : referenceCalls(g.entry))
      if (!contains(g.functions, task)) suspects.insert(task);
  // The mistake's tasks are the tags its hint names, "(EX2.3)".
  static const std::regex tag(R"(EX\d+\.\d+)");
  const std::string& hint = mistake.hint;
  for (auto it = std::sregex_iterator(hint.begin(), hint.end(), tag); it != std::sregex_iterator(); ++it)
    for (const std::string& suspect : suspects)
      if (suspect.starts_with(it->str() + " ")) return true;
  return false;
}

std::vector<std::pair<std::string, double>> tasksToFix(const GradeRun& run) {
  std::map<std::string, double> lost;
  for (const SceneGrade& g : run.scenes)
    if (!g.localisation.look_at.empty()) lost[g.localisation.look_at] += g.max_points - g.points;
  std::vector<std::pair<std::string, double>> ranked(lost.begin(), lost.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return ranked;
}

}  // namespace shadelab::grader

#include "shadelab/grader/grade.h"

#include "shadelab/atomic_file.h"
#include "shadelab/grader/envelope.h"
#include "shadelab/grader/localise.h"
#include "shadelab/grader/look_hints.h"
#include "shadelab/grader/mistake_naming.h"
#include "shadelab/grader/reference_timings.h"
#include "shadelab/grader/timing.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>

namespace shadelab::grader {

namespace fs = std::filesystem;

const char* toString(Status status) {
  switch (status) {
    case Status::Pass: return "pass";
    case Status::Warn: return "warn";
    case Status::Fail: return "fail";
    case Status::NotImplemented: return "not implemented";
    case Status::CompileError: return "compile error";
    case Status::Error: return "error";
    case Status::Crash: return "crash";
    case Status::Timeout: return "timeout";
    case Status::OutOfMemory: return "out of memory";
    case Status::MissingReference: return "no reference";
  }
  return "?";
}

bool GradeRun::allPassed() const {
  for (const auto& s : scenes)
    if (s.status != Status::Pass && s.status != Status::Warn) return false;
  for (const auto& g : unit_groups)
    if (g.status != "pass") return false;
  return !scenes.empty();
}

namespace {

Status statusOf(Outcome outcome) {
  switch (outcome) {
    case Outcome::Rendered: return Status::Pass;
    case Outcome::NotImplemented: return Status::NotImplemented;
    case Outcome::Crashed: return Status::Crash;
    case Outcome::TimedOut: return Status::Timeout;
    case Outcome::OutOfMemory: return Status::OutOfMemory;
    case Outcome::StudentError:
    case Outcome::FrameworkError: return Status::Error;
  }
  return Status::Error;
}

void writeImages(SceneGrade& g, const Image& actual, const Image* expected, const Image& envelope,
                 const fs::path& report_dir) {
  const fs::path base = report_dir / g.entry.exercise / g.entry.name;
  g.files["actual"] = base.string() + ".actual.png";
  writeImage(g.files["actual"], actual);
  if (expected == nullptr) return;
  // The reference is a PNG already: copied, not decoded and encoded again.
  g.files["expected"] = base.string() + ".expected.png";
  copyFileAtomically(g.entry.reference, g.files["expected"]);
  if (g.status == Status::Pass) return;
  g.files["difference"] = base.string() + ".difference.png";
  writeImage(g.files["difference"], differenceImage(actual, *expected));
  g.files["heatmap"] = base.string() + ".heatmap.png";
  writeImage(g.files["heatmap"], heatmapImage(g.comparison));
  if (g.comparison.stiff_pixels == 0) return;
  g.files["stiff"] = base.string() + ".stiff.png";
  writeImage(g.files["stiff"], stiffOverlay(*expected, envelope, g.tolerance.channel_threshold));
}

// The comparison's verdict and credit, with what the numbers alone miss: a
// render that only passes because the 8-bit framebuffer hid NaN or negative
// values is a warning, not a clean pass.
void score(SceneGrade& g) {
  const Comparison& c = g.comparison;
  g.status = c.verdict == Verdict::Pass ? Status::Pass : c.verdict == Verdict::Warn ? Status::Warn : Status::Fail;
  g.message = c.reason;
  g.points = c.credit * g.max_points;
  if (g.status == Status::Pass && g.numeric.any()) {
    g.status = Status::Warn;
    g.message = "accepted, but your output held NaN, infinite or negative values (listed below)";
  }
}

// Runs task(0..count-1) on up to `jobs` threads; the first exception, in
// index order, is rethrown once all have finished.
void forEachInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < count;) {
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::clamp(jobs, 1, 16) && static_cast<std::size_t>(t) < count; ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  for (const auto& error : errors)
    if (error) std::rethrow_exception(error);
}

// The student's render of each lighting term of the failing lit scenes, in one
// more round of workers, against the stored term references.
void breakDownTerms(std::vector<SceneGrade>& grades, const std::vector<Scene>& scenes, const GradeOptions& options) {
  std::vector<Scene> variants;
  std::vector<std::pair<std::size_t, Term>> owner;
  for (std::size_t i = 0; i < grades.size(); ++i)
    if (grades[i].status == Status::Fail && hasTermBreakdown(scenes[i]))
      for (Term t : kTerms) {
        variants.push_back(isolateTerm(scenes[i], t));
        owner.emplace_back(i, t);
      }
  if (variants.empty()) return;
  std::vector<const Scene*> pointers;
  for (const auto& v : variants) pointers.push_back(&v);
  const auto rendered = renderInWorkers(pointers, options.workers);
  for (std::size_t k = 0; k < variants.size(); ++k) {
    SceneGrade& g = grades[owner[k].first];
    TermCheck check;
    check.term = owner[k].second;
    const fs::path reference = termReference(g.entry, check.term);
    const WorkerResult& r = rendered[k];
    if (r.outcome != Outcome::Rendered) {
      check.message = std::string(toString(r.outcome)) + ": " + r.message;
    } else if (!fs::exists(reference)) {
      check.message = "no term reference " + reference.string() + "; run `shadelab refs update --only terms`";
    } else {
      const Image expected = readImage(reference);
      const Comparison c = compareImages(r.render.image, expected, g.tolerance);
      check.rendered = true;
      check.matches = c.passed;
      check.failing_fraction = c.failing_fraction;
      check.max_error = c.matched_max_error;
      check.message = c.passed ? "matches" : c.reason;
      // A non-finite value in this term alone (the other terms' renders leave it out).
      if (const NumericIssues& n = r.render.numeric; n.nan + n.inf > 0)
        check.message += "; your " + std::string(toString(check.term)) + " term was not finite at " +
                         std::to_string(n.nan + n.inf) + " channel values (" + std::to_string(n.nan) + " NaN, " +
                         std::to_string(n.inf) + " infinite; first at pixel " + std::to_string(n.first_x) + ", " +
                         std::to_string(n.first_y) + ")";
      if (!options.report_dir.empty()) {
        const std::string base = (options.report_dir / g.entry.exercise / g.entry.name).string() + "." + toString(check.term);
        g.files[std::string(toString(check.term)) + ".actual"] = base + ".actual.png";
        writeImage(base + ".actual.png", r.render.image);
        g.files[std::string(toString(check.term)) + ".expected"] = base + ".expected.png";
        writeImage(base + ".expected.png", expected);
      }
    }
    g.terms.push_back(std::move(check));
  }
}

// One line for the table: which terms differ.
std::string termSummary(const std::vector<TermCheck>& terms) {
  std::string wrong, right;
  for (const auto& t : terms) {
    if (!t.rendered) continue;
    std::string& list = t.matches ? right : wrong;
    list += (list.empty() ? "" : ", ") + std::string(toString(t.term));
  }
  if (wrong.empty() && right.empty()) return "";
  if (wrong.empty()) return "each term alone matches (" + right + "): the error is in how they are combined";
  return "wrong term" + std::string(wrong.find(',') == std::string::npos ? ": " : "s: ") + wrong +
         (right.empty() ? "" : "; right: " + right);
}

// A stub the scene cannot do without, though it does not test it: say so, so
// that the student sees the scene is not about that function.
void explainNeededStub(SceneGrade& g) {
  if (g.status != Status::NotImplemented) return;
  for (const auto& call : g.roles.also_calls) {
    if (!g.message.starts_with(call + " ")) continue;
    g.message += "; this scene tests " + joinCalls(g.roles.tests) + ", but cannot render without " + call;
    return;
  }
}

// The solutions' render times beside the student's. They only inform: a
// malformed timings file is reported and grading goes on.
void attachReferenceTimes(GradeRun& run) {
  for (const auto& g : run.scenes)
    if (!g.gl.renderer.empty()) {
      run.machine = describeMachine(g.gl.renderer);
      break;
    }
  try {
    for (auto& g : run.scenes)
      if (const auto t = referenceTiming(g.entry, &run.reference_timing_machine)) g.reference_render_ms = t->median;
  } catch (const SceneError& e) {
    std::cerr << "warning: " << e.what() << " (render times are shown without the reference's)\n";
  }
}

}  // namespace

GradeRun grade(const GradeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GradeRun run;
  run.implementation = options.implementation;
  run.held_out_included = options.include_held_out;
  run.isolation = isolationFor(options.workers);
  // All the scenes a student may look at (mistake naming cites them), and those graded.
  const auto discovered = discoverScenes(options.root, options.include_held_out);
  const auto entries = filterScenes(discovered, options.patterns);
  const std::vector<KnownMistake> catalogue = loadMistakeCatalogue(options.root);
  std::vector<Scene> scenes;
  std::vector<Grading> gradings;
  for (const auto& e : entries) {  // a bad scene (or its "grading") stops here, before any render
    scenes.push_back(loadScene(e.file));
    gradings.push_back(sceneGrading(scenes.back()));
  }
  std::vector<const Scene*> pointers;
  for (const auto& s : scenes) pointers.push_back(&s);
  auto lap_start = start;
  const auto lap = [&](const char* phase) {  // where a grading's time goes (docs/performance.md)
    const auto now = std::chrono::steady_clock::now();
    run.phase_seconds[phase] += std::chrono::duration<double>(now - lap_start).count();
    lap_start = now;
  };
  lap("load scenes");
  const auto rendered = renderInWorkers(pointers, options.workers);
  lap("render");

  // Each scene's comparison and images are its own: spread over the jobs.
  run.scenes.resize(entries.size());
  forEachInParallel(entries.size(), options.workers.jobs, [&](std::size_t i) {
    const Scene& scene = scenes[i];
    const WorkerResult& r = rendered[i];
    SceneGrade& g = run.scenes[i];
    g.entry = entries[i];
    g.title = scene.title;
    // What this run called; a run that stopped early (not implemented, a
    // crash) called only part of it: what the solutions' run called instead.
    g.functions = r.outcome == Outcome::Rendered ? r.called : referenceCalls(g.entry);
    g.roles = callRoles(gradings[i], g.functions);
    g.max_points = gradings[i].points;
    g.tolerance = gradings[i].tolerance;
    g.render_ms = r.render.milliseconds;
    g.gl = r.render.gl;
    g.gl_errors = r.render.gl_errors;
    g.numeric = r.render.numeric;
    for (const LookMaterial& look : r.render.looks)
      for (std::string& hint : lookHints(look)) g.hints.push_back(std::move(hint));
    g.status = statusOf(r.outcome);
    g.message = r.message;
    explainNeededStub(g);
    if (r.outcome != Outcome::Rendered) return;
    std::optional<Image> expected;
    Image envelope;
    if (!fs::exists(g.entry.reference)) {
      g.status = Status::MissingReference;
      g.message = "no reference image " + g.entry.reference.string() + "; run `shadelab refs update`";
    } else {
      expected = readImage(g.entry.reference);
      envelope = loadEnvelope(g.entry);
      g.comparison = compareImages(r.render.image, *expected, g.tolerance, envelope);
      score(g);
      if (g.status == Status::Fail)
        g.mistake_candidates = mistakeCandidates(r.render.image, g.comparison, g.entry, g.tolerance, catalogue);
    }
    if (!options.report_dir.empty()) writeImages(g, r.render.image, expected ? &*expected : nullptr, envelope, options.report_dir);
  });
  for (const auto& g : run.scenes) {
    run.points += g.points;
    run.max_points += g.max_points;
  }
  lap("compare and write images");
  breakDownTerms(run.scenes, scenes, options);
  lap("term breakdown");
  if (!options.unit_tests_dir.empty()) {
    // Student code runs only in the sandboxed server; trusted code in process.
    const UnitIsolation unit_isolation = run.isolation == Isolation::Bwrap ? UnitIsolation::Bwrap
                                         : options.workers.trusted ? UnitIsolation::InProcess
                                                                   : UnitIsolation::Rlimits;
    UnitTestOptions unit_options;
    unit_options.tests_dir = options.unit_tests_dir;
    unit_options.module = options.workers.module;
    unit_options.root = options.root;
    unit_options.isolation = unit_isolation;
    unit_options.exercises = options.unit_exercises;
    run.unit_groups = runUnitTests(unit_options);
    for (const auto& g : run.unit_groups) run.points += g.points, run.max_points += g.max_points;
    lap("unit tests");
  }
  run.localisation_renders = localiseFailures(run.scenes, scenes, run.unit_groups, options);
  lap("localisation");
  // Consistent or silent, against the stored scenes a student can look at too.
  nameMistakes(run.scenes, discovered, !options.unit_tests_dir.empty());
  for (auto& g : run.scenes)
    g.term_summary = termSummary(g.terms);
  attachReferenceTimes(run);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace shadelab::grader

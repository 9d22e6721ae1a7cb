#include "shadelab/grader/refs.h"

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"
#include "shadelab/grader/envelope.h"
#include "shadelab/grader/mistakes.h"
#include "shadelab/grader/reference_timings.h"
#include "shadelab/grader/timing.h"
#include "shadelab/grader/terms.h"

#include <algorithm>
#include <functional>
#include <map>
#include <random>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRendererKey = "shadelab:renderer";

std::string stamp(const GlInfo& gl) { return gl.renderer + " | GL " + gl.version + " | " + gl.backend; }

// One image to make or check: a scene (or a variant of it), the module that
// renders it and the file it belongs in.
struct Job {
  const SceneEntry* entry;
  Scene scene;
  Tolerance tolerance;  // the scene's (shadelab/grader/tolerance.h)
  fs::path module, file;
  std::string label;  // for the output, e.g. "02_lighting/spot_gl [specular]"
  ImageMetadata metadata;
};

bool isReference(const Job& job) { return job.file == job.entry->reference; }

struct Selection {
  std::vector<SceneEntry> entries;
  std::vector<Scene> scenes;
  std::vector<Grading> gradings;  // one per scene
};

Selection select(const RefsOptions& options) {
  Selection s;
  s.entries = filterScenes(discoverScenes(options.root, /*include_held_out=*/true), options.patterns);
  for (const auto& e : s.entries) {
    s.scenes.push_back(loadScene(e.file));
    s.gradings.push_back(sceneGrading(s.scenes.back()));
  }
  return s;
}

// Renders the jobs, grouped by module (one worker pool each), and calls
// use(job, result) in job order; returns the number of failures.
std::size_t renderJobs(const std::vector<Job>& jobs, const WorkerOptions& workers, std::ostream& out,
                       const std::function<bool(const Job&, const WorkerResult&)>& use) {
  std::size_t failures = 0;
  for (std::size_t begin = 0; begin < jobs.size();) {
    std::size_t end = begin;
    std::vector<const Scene*> scenes;
    while (end < jobs.size() && jobs[end].module == jobs[begin].module) scenes.push_back(&jobs[end++].scene);
    WorkerOptions options = workers;
    options.module = jobs[begin].module;
    const auto results = renderInWorkers(scenes, options);
    for (std::size_t i = begin; i < end; ++i) {
      const WorkerResult& r = results[i - begin];
      if (r.outcome != Outcome::Rendered) {
        out << jobs[i].label << ": FAIL: " << toString(r.outcome) << ": " << r.message << "\n";
        ++failures;
      } else if (!use(jobs[i], r)) {
        ++failures;
      }
    }
    begin = end;
  }
  return failures;
}

// The references are rendered by the traced solutions when they are built:
// the same images, and every function each scene calls, helpers included.
fs::path referenceModule(const RefsOptions& options) {
  const fs::path traced = options.modules_dir / "shadelab_solutions_traced.so";
  return fs::exists(traced) ? traced : options.workers.module;
}

std::vector<Job> referenceJobs(const Selection& s, const RefsOptions& options, bool include_terms, bool include_references) {
  std::vector<Job> jobs;
  if (include_references)
    for (std::size_t i = 0; i < s.entries.size(); ++i)
      jobs.push_back({&s.entries[i], s.scenes[i], s.gradings[i].tolerance, referenceModule(options), s.entries[i].reference, s.entries[i].id(),
                      {{"shadelab:scene", s.entries[i].id()}}});
  for (std::size_t i = 0; i < s.entries.size(); ++i) {
    const SceneEntry& e = s.entries[i];
    if (include_terms && hasTermBreakdown(s.scenes[i]))
      for (Term t : kTerms)
        jobs.push_back({&e, isolateTerm(s.scenes[i], t), s.gradings[i].tolerance, options.workers.module, termReference(e, t),
                        e.id() + " [" + toString(t) + "]", {{"shadelab:scene", e.id()}, {"shadelab:term", toString(t)}}});
  }
  return jobs;
}

fs::path mistakeModule(const RefsOptions& options, const std::string& name) {
  return options.modules_dir / ("shadelab_mistake_" + name + ".so");
}

void removeIfPresent(const fs::path& file) {
  std::error_code error;
  fs::remove(file, error);
}

// Bit-exact against the renderer that made it; another renderer (another
// Mesa, a GPU driver) may round differently, within the scene's tolerance.
bool agrees(const Job& job, const WorkerResult& w, std::ostream& out) {
  if (!fs::exists(job.file)) {
    out << job.label << ": FAIL: no reference " << job.file.string() << " (run `shadelab refs update`)\n";
    return false;
  }
  const auto metadata = readImageMetadata(job.file);
  const auto made_by = metadata.count(kRendererKey) ? metadata.at(kRendererKey) : std::string("unknown");
  const bool same_renderer = made_by == stamp(w.render.gl);
  Tolerance tolerance = job.tolerance;
  if (same_renderer) tolerance.channel_threshold = 0, tolerance.position_tolerance = 0, tolerance.max_failing_fraction = 0;
  const Comparison c = compareImages(w.render.image, readImage(job.file), tolerance);
  if (!c.passed) {
    out << job.label << ": FAIL: the solutions no longer reproduce " << job.file.string() << " (max error "
        << c.max_error << "/255, " << c.failing_pixels << " pixels over " << tolerance.channel_threshold << "/255)\n";
    return false;
  }
  if (isReference(job) && (metadata.count(kCallsMetadataKey) ? metadata.at(kCallsMetadataKey) : "") != joinCalls(w.called)) {
    out << job.label << ": FAIL: the solutions now call " << joinCalls(w.called) << ", the reference says "
        << (metadata.count(kCallsMetadataKey) ? metadata.at(kCallsMetadataKey) : "nothing") << " (run `shadelab refs update`)\n";
    return false;
  }
  out << job.label << ": ok"
      << (same_renderer ? " (bit-exact)" : " (within the scene's tolerance: made by " + made_by + ")") << "\n";
  return true;
}

// The solutions' code variants that this machine can run (envelope.h), and
// in `unavailable` the names of those it cannot (not built, or the CPU lacks FMA).
std::vector<fs::path> codeVariantModules(const RefsOptions& options, std::vector<std::string>& unavailable) {
  std::vector<fs::path> modules;
  for (const CodeVariant& v : kCodeVariants) {
    const fs::path module = options.modules_dir / (std::string("shadelab_solutions_") + v.name + ".so");
    if (fs::exists(module) && codeVariantRunsHere(v)) modules.push_back(module);
    else unavailable.push_back(v.name);
  }
  return modules;
}

// Each scene's envelope renders (envelope.h): kEnvelopeVariants perturbed
// scenes by the solutions, then the scene as it is by each code variant (one
// worker pool per module). make(job, variants, renderer) gets one scene's
// images once all of them are in; a scene with a failed render is skipped,
// and counted as a failure.
using MakeEnvelope = std::function<bool(const Job&, const std::vector<Image>&, const std::string&)>;
std::size_t renderEnvelopes(const Selection& s, const RefsOptions& options, const std::vector<fs::path>& code_variants,
                            std::ostream& out, const MakeEnvelope& make) {
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < s.entries.size(); ++i)
    for (int v = 0; v < kEnvelopeVariants; ++v)
      jobs.push_back({&s.entries[i], perturbedScene(s.scenes[i], v), s.gradings[i].tolerance, options.workers.module,
                      envelopeFile(s.entries[i]), s.entries[i].id() + " [envelope " + std::to_string(v) + "]", {}});
  for (const fs::path& module : code_variants)
    for (std::size_t i = 0; i < s.entries.size(); ++i)
      jobs.push_back({&s.entries[i], s.scenes[i], s.gradings[i].tolerance, module, envelopeFile(s.entries[i]),
                      s.entries[i].id() + " [envelope " + module.stem().string() + "]", {}});
  const std::size_t per_scene = kEnvelopeVariants + code_variants.size();
  std::vector<std::vector<Image>> variants(s.entries.size());  // per scene, indexed as s.entries
  std::string renderer;
  std::size_t failures = renderJobs(jobs, options.workers, out, [&](const Job& job, const WorkerResult& w) {
    variants[static_cast<std::size_t>(job.entry - s.entries.data())].push_back(w.render.image);
    renderer = stamp(w.render.gl);
    return true;
  });
  // jobs[i] is scene i's first perturbed render: the job that stands for the scene.
  for (std::size_t i = 0; i < s.entries.size(); ++i)
    if (variants[i].size() == per_scene && !make(jobs[i * kEnvelopeVariants], variants[i], renderer)) ++failures;
  return failures;
}

// One scene's stiffness: its pixels with slack above the threshold, and their share.
struct Stiffness {
  std::string scene;
  long pixels = 0;
  double fraction = 0;
};

// "02_lighting: 812 stiff pixels in 9 of 61 scenes; flagged (over 1% stiff): a, b" per exercise.
void reportStiffness(const std::map<std::string, std::vector<Stiffness>>& stiff, std::ostream& out) {
  for (const auto& [exercise, scenes] : stiff) {
    long scenes_with = 0, pixels = 0;
    std::string flagged;
    for (const Stiffness& s : scenes) {
      scenes_with += s.pixels > 0;
      pixels += s.pixels;
      if (s.fraction > kIllPosedStiffFraction) flagged += (flagged.empty() ? "" : ", ") + s.scene;
    }
    out << exercise << ": " << pixels << " stiff pixels (slack above the threshold) in " << scenes_with << " of "
        << scenes.size() << " scenes"
        << (flagged.empty() ? "; none flagged"
                            : "; flagged (over " + std::to_string(int(kIllPosedStiffFraction * 100)) +
                                  "% stiff): " + flagged)
        << "\n";
  }
}

// Every selected scene rendered by the solutions kRounds times, one render at a
// time, each round in its own order (a burst of load spreads over all scenes);
// each exercise's refs/timings.json gets the median and range.
constexpr int kTimingRounds = 5;

std::size_t measureTimings(const Selection& s, const RefsOptions& options, std::ostream& out) {
  WorkerOptions workers = options.workers;  // the plain solutions: the traced ones record calls
  workers.jobs = 1;
  workers.shuffle_seed = 0;
  std::vector<std::vector<double>> samples(s.entries.size());
  std::string renderer;
  std::size_t failures = 0;
  std::mt19937_64 random(1);
  for (int round = 0; round < kTimingRounds; ++round) {
    std::vector<std::size_t> order(s.entries.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), random);
    std::vector<const Scene*> scenes;
    for (std::size_t i : order) scenes.push_back(&s.scenes[i]);
    const auto results = renderInWorkers(scenes, workers);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const WorkerResult& r = results[k];
      if (r.outcome == Outcome::Rendered) {
        samples[order[k]].push_back(r.render.milliseconds);
        renderer = r.render.gl.renderer;
      } else if (round == 0) {
        out << s.entries[order[k]].id() << " [timing]: FAIL: " << toString(r.outcome) << ": " << r.message << "\n";
        ++failures;
      }
    }
  }
  std::map<fs::path, ReferenceTimings> files;
  for (std::size_t i = 0; i < s.entries.size(); ++i) {
    if (samples[i].empty()) continue;
    const fs::path file = timingsFile(s.entries[i]);
    if (!files.count(file)) files[file] = loadReferenceTimings(file);  // other scenes' timings stay
    ReferenceTimings& t = files[file];
    t.machine = describeMachine(renderer);
    t.rounds = kTimingRounds;
    t.scenes[s.entries[i].name] = intervalOf(samples[i]);
  }
  for (const auto& [file, timings] : files) {
    saveReferenceTimings(timings, file);
    out << "timings: wrote " << file.string() << " (" << timings.scenes.size() << " scenes, median of " << kTimingRounds
        << " on " << timings.machine << ")\n";
  }
  return failures;
}

// The catalogue, or the part of it --mistake names (an unknown name is an error).
std::vector<KnownMistake> selectedMistakes(const RefsOptions& options) {
  std::vector<KnownMistake> all = loadMistakeCatalogue(options.root), chosen;
  for (const auto& name : options.mistakes) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const KnownMistake& m) { return m.name == name; });
    if (it == all.end())
      throw std::invalid_argument("--mistake " + name + ": no such mistake in solutions/mistakes.json");
    chosen.push_back(*it);
  }
  return options.mistakes.empty() ? all : chosen;
}

}  // namespace

int updateReferences(const RefsOptions& options, std::ostream& out) {
  const Selection s = select(options);
  std::size_t written = 0;
  const auto write = [&](const Job& job, const WorkerResult& w) {
    ImageMetadata metadata = job.metadata;
    metadata[kRendererKey] = stamp(w.render.gl);
    // What the solutions' render called: `list`, the report's "needs".
    if (isReference(job)) metadata[kCallsMetadataKey] = joinCalls(w.called);
    fs::create_directories(job.file.parent_path());
    writeImage(job.file, w.render.image, PixelDepth::UInt8, metadata);
    out << job.label << ": wrote " << job.file.string() << "\n";
    ++written;
    return true;
  };
  // Term images of scenes that are no longer lit would mislead: remove them first.
  if (options.kinds.terms)
    for (const auto& e : s.entries)
      for (Term t : kTerms) removeIfPresent(termReference(e, t));
  std::size_t failures =
      renderJobs(referenceJobs(s, options, options.kinds.terms, options.kinds.references), options.workers, out, write);

  if (options.kinds.mistakes) {
    for (const KnownMistake& mistake : selectedMistakes(options)) {
      if (!fs::exists(mistakeModule(options, mistake.name))) {
        out << mistake.name << ": FAIL: no module " << mistakeModule(options, mistake.name).string()
            << " (build the target shadelab_mistakes)\n";
        ++failures;
        continue;
      }
      std::vector<Job> jobs;
      for (std::size_t i = 0; i < s.entries.size(); ++i) {
        removeIfPresent(mistakeReference(s.entries[i], mistake.name));
        jobs.push_back({&s.entries[i], s.scenes[i], s.gradings[i].tolerance, mistakeModule(options, mistake.name),
                        mistakeReference(s.entries[i], mistake.name), s.entries[i].id() + " [" + mistake.name + "]",
                        mistakeMetadata(mistake, s.entries[i].id())});
      }
      std::size_t kept = 0;
      // A mistake's render is kept only where it fails the scene: elsewhere the
      // mistake is invisible and naming it would be a guess. A mistake that
      // throws or crashes on a scene simply has no image there.
      renderJobs(jobs, options.workers, out, [&](const Job& job, const WorkerResult& w) {
        if (!fs::exists(job.entry->reference)) return true;
        if (compareImages(w.render.image, readImage(job.entry->reference), job.tolerance).passed)
          return true;
        ++kept;
        return write(job, w);
      });
      out << mistake.name << ": fails " << kept << " of " << jobs.size() << " scenes\n";
    }
  }
  if (options.kinds.envelopes) {
    std::map<std::string, std::vector<Stiffness>> stiff;
    std::vector<std::string> unavailable;
    const auto code_variants = codeVariantModules(options, unavailable);
    for (const auto& name : unavailable) {
      // An envelope made without one would be narrower than the one the team ships.
      out << "envelopes: FAIL: the solutions' code variant \"" << name << "\" cannot run here (build shadelab_solutions_"
          << name << "; the \"fma\" variant needs a CPU with FMA)\n";
      ++failures;
    }
    if (unavailable.empty()) failures += renderEnvelopes(s, options, code_variants, out, [&](const Job& job, const std::vector<Image>& variants,
                                                     const std::string& renderer) {
      const SceneEntry& e = *job.entry;
      if (!fs::exists(e.reference)) return true;  // no reference, no envelope
      const Image envelope = envelopeFrom(readImage(e.reference), variants);
      const long pixels = stiffPixels(envelope), wide = stiffPixels(envelope, job.tolerance.channel_threshold);
      stiff[e.exercise].push_back({e.name, wide, double(wide) / std::max(1.0, double(envelope.width) * envelope.height)});
      removeIfPresent(envelopeFile(e));
      if (pixels == 0) return true;
      fs::create_directories(envelopeFile(e).parent_path());
      writeImage(envelopeFile(e), envelope, PixelDepth::UInt8, {{"shadelab:scene", e.id()}, {kRendererKey, renderer}});
      out << e.id() << " [envelope]: slack on " << pixels << " pixels, " << wide << " stiff (above the threshold), wrote "
          << envelopeFile(e).string() << "\n";
      ++written;
      return true;
    });
    reportStiffness(stiff, out);
  }
  if (options.kinds.timings) failures += measureTimings(s, options, out);
  out << written << " images written" << (failures ? ", " + std::to_string(failures) + " failures" : "") << "\n";
  return failures == 0 ? 0 : 1;
}

int checkReferences(const RefsOptions& options, std::ostream& out) {
  const Selection s = select(options);
  std::vector<Job> jobs = referenceJobs(s, options, options.kinds.terms, options.kinds.references);
  if (options.kinds.mistakes)
    for (const KnownMistake& mistake : selectedMistakes(options))
      for (std::size_t i = 0; i < s.entries.size(); ++i)
        if (fs::exists(mistakeReference(s.entries[i], mistake.name)))
          jobs.push_back({&s.entries[i], s.scenes[i], s.gradings[i].tolerance, mistakeModule(options, mistake.name),
                          mistakeReference(s.entries[i], mistake.name), s.entries[i].id() + " [" + mistake.name + "]",
                          {}});
  std::size_t failures =
      renderJobs(jobs, options.workers, out, [&](const Job& job, const WorkerResult& w) { return agrees(job, w, out); });
  std::size_t checked = jobs.size();
  if (options.kinds.envelopes) {
    // Made from the same renders by the same renderer: equal to the bit. Where a
    // code variant cannot run here, the stored envelope must cover this machine's.
    checked += s.entries.size();
    std::vector<std::string> unavailable;
    const auto code_variants = codeVariantModules(options, unavailable);
    std::string without;
    for (const auto& name : unavailable) without += (without.empty() ? "" : ", ") + name;
    failures += renderEnvelopes(s, options, code_variants, out, [&](const Job& job, const std::vector<Image>& variants,
                                                                    const std::string& renderer) {
      const SceneEntry& e = *job.entry;
      if (!fs::exists(e.reference)) return true;
      const auto made_by = readImageMetadata(e.reference);
      if (!made_by.count(kRendererKey) || made_by.at(kRendererKey) != renderer) {
        out << e.id() << " [envelope]: ok (made by another renderer: not compared)\n";
        return true;
      }
      const Image made = envelopeFrom(readImage(e.reference), variants);
      const Image stored = loadEnvelope(e);
      const bool same = without.empty() ? (stored.empty() ? stiffPixels(made) == 0 : stored.pixels == made.pixels)
                                        : covers(stored, made);
      out << e.id() << " [envelope]: "
          << (!same ? "FAIL: the solutions' envelope renders no longer give " + envelopeFile(e).string() +
                          " (run `shadelab refs update --only envelopes`)"
              : without.empty() ? std::string("ok")
                                : "ok (covers this machine's renders; without the code variants " + without +
                                      ", which cannot run here)")
          << "\n";
      return same;
    });
  }
  if (options.kinds.timings)
    for (const auto& e : s.entries) {
      ++checked;
      if (!referenceTiming(e)) {
        out << e.id() << " [timing]: FAIL: " << timingsFile(e).string()
            << " has no render time for it (run `shadelab refs update --only timings`)\n";
        ++failures;
      }
    }
  out << checked - failures << "/" << checked << " references agree with the solutions\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace shadelab::grader

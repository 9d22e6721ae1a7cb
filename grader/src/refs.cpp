#include "shadelab/grader/refs.h"

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRendererKey = "shadelab:renderer";

std::string stamp(const GlInfo& gl) { return gl.renderer + " | GL " + gl.version + " | " + gl.backend; }

struct Rendered {
  std::vector<SceneEntry> entries;
  std::vector<Scene> scenes;
  std::vector<WorkerResult> results;
};

Rendered renderAll(const RefsOptions& options) {
  Rendered r;
  r.entries = filterScenes(discoverScenes(options.root, /*include_held_out=*/true), options.patterns);
  for (const auto& e : r.entries) r.scenes.push_back(loadScene(e.file));
  std::vector<const Scene*> pointers;
  for (const auto& s : r.scenes) pointers.push_back(&s);
  r.results = renderInWorkers(pointers, options.workers);
  return r;
}

}  // namespace

int updateReferences(const RefsOptions& options, std::ostream& out) {
  const Rendered r = renderAll(options);
  int failures = 0;
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const auto& e = r.entries[i];
    const auto& w = r.results[i];
    if (w.outcome != Outcome::Rendered) {
      out << e.id() << ": NOT written: the solutions gave " << toString(w.outcome) << ": " << w.message << "\n";
      ++failures;
      continue;
    }
    writeImage(e.reference, w.render.image, PixelDepth::UInt8,
               {{kRendererKey, stamp(w.render.gl)}, {"shadelab:scene", e.id()}});
    out << e.id() << ": wrote " << e.reference.string() << "\n";
  }
  out << r.entries.size() - failures << "/" << r.entries.size() << " references written\n";
  return failures == 0 ? 0 : 1;
}

int checkReferences(const RefsOptions& options, std::ostream& out) {
  const Rendered r = renderAll(options);
  int failures = 0;
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const auto& e = r.entries[i];
    const auto& w = r.results[i];
    if (w.outcome != Outcome::Rendered) {
      out << e.id() << ": FAIL: the solutions gave " << toString(w.outcome) << ": " << w.message << "\n";
      ++failures;
      continue;
    }
    if (!fs::exists(e.reference)) {
      out << e.id() << ": FAIL: no reference " << e.reference.string() << " (run `shadelab refs update`)\n";
      ++failures;
      continue;
    }
    const auto metadata = readImageMetadata(e.reference);
    const auto made_by = metadata.count(kRendererKey) ? metadata.at(kRendererKey) : std::string("unknown");
    const bool same_renderer = made_by == stamp(w.render.gl);
    Tolerance tolerance = r.scenes[i].grading.tolerance;
    if (same_renderer) tolerance = {0, 0.0};
    const Comparison c = compareImages(w.render.image, readImage(e.reference), tolerance);
    if (!c.passed) {
      out << e.id() << ": FAIL: the solutions no longer reproduce " << e.reference.string() << " (max error "
          << c.max_error << "/255, " << c.failing_pixels << " pixels over " << tolerance.channel_threshold
          << "/255)\n";
      ++failures;
    } else {
      out << e.id() << ": ok" << (same_renderer ? " (bit-exact)" : " (within the scene's tolerance: made by " + made_by + ")")
          << "\n";
    }
  }
  out << r.entries.size() - failures << "/" << r.entries.size() << " references agree with the solutions\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace shadelab::grader

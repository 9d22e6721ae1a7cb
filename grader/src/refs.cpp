#include "shadelab/grader/refs.h"

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRendererKey = "shadelab:renderer";

std::string stamp(const GlInfo& gl) { return gl.renderer + " | GL " + gl.version + " | " + gl.backend; }

// Renders every selected scene (public and held-out) with the solutions and
// calls use(entry, scene, result) for each that rendered; use returns false for
// a failure. Prints one line per scene and a summary; returns the exit code.
template <typename Use>
int forEachRendered(const RefsOptions& options, std::ostream& out, const char* summary, Use use) {
  const auto entries = filterScenes(discoverScenes(options.root, /*include_held_out=*/true), options.patterns);
  std::vector<Scene> scenes;
  for (const auto& e : entries) scenes.push_back(loadScene(e.file));
  std::vector<const Scene*> pointers;
  for (const auto& s : scenes) pointers.push_back(&s);
  const auto results = renderInWorkers(pointers, options.workers);
  std::size_t failures = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const WorkerResult& w = results[i];
    if (w.outcome != Outcome::Rendered) {
      out << entries[i].id() << ": FAIL: the solutions gave " << toString(w.outcome) << ": " << w.message << "\n";
      ++failures;
    } else if (!use(entries[i], scenes[i], w)) {
      ++failures;
    }
  }
  out << entries.size() - failures << "/" << entries.size() << " " << summary << "\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

int updateReferences(const RefsOptions& options, std::ostream& out) {
  return forEachRendered(options, out, "references written", [&](const SceneEntry& e, const Scene&, const WorkerResult& w) {
    writeImage(e.reference, w.render.image, PixelDepth::UInt8,
               {{kRendererKey, stamp(w.render.gl)}, {"shadelab:scene", e.id()}});
    out << e.id() << ": wrote " << e.reference.string() << "\n";
    return true;
  });
}

int checkReferences(const RefsOptions& options, std::ostream& out) {
  return forEachRendered(options, out, "references agree with the solutions",
                         [&](const SceneEntry& e, const Scene& scene, const WorkerResult& w) {
    if (!fs::exists(e.reference)) {
      out << e.id() << ": FAIL: no reference " << e.reference.string() << " (run `shadelab refs update`)\n";
      return false;
    }
    const auto metadata = readImageMetadata(e.reference);
    const auto made_by = metadata.count(kRendererKey) ? metadata.at(kRendererKey) : std::string("unknown");
    const bool same_renderer = made_by == stamp(w.render.gl);
    // Bit-exact against the renderer that made it; another renderer (another
    // Mesa, a GPU driver) may round differently, within the scene's tolerance.
    Tolerance tolerance = scene.grading.tolerance;
    if (same_renderer) tolerance.channel_threshold = 0, tolerance.position_tolerance = 0, tolerance.max_failing_fraction = 0;
    const Comparison c = compareImages(w.render.image, readImage(e.reference), tolerance);
    if (!c.passed) {
      out << e.id() << ": FAIL: the solutions no longer reproduce " << e.reference.string() << " (max error "
          << c.max_error << "/255, " << c.failing_pixels << " pixels over " << tolerance.channel_threshold << "/255)\n";
      return false;
    }
    out << e.id() << ": ok"
        << (same_renderer ? " (bit-exact)" : " (within the scene's tolerance: made by " + made_by + ")") << "\n";
    return true;
  });
}

}  // namespace shadelab::grader

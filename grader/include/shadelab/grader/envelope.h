// Acceptance envelopes (docs/grading.md, "Envelopes"): where a scene is stiff,
// the solutions' own render changes when the inputs a student's code reads move
// by a few ulps (a light tangent to a surface, a spot-cone edge, a texel
// boundary), so correct code that rounds differently may land on either side.
// `refs update` renders each scene again under such perturbations and stores,
// per pixel, how far those renders stray from the reference (the slack); the
// comparison allows the slack on top of the channel threshold.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <vector>

namespace shadelab::grader {

// Renders per scene that make its envelope.
inline constexpr int kEnvelopeVariants = 6;
// A scene stiff (slack above its threshold) on more than this share of its pixels is flagged by `refs
// update` as ill-posed: redesign it, or say why in its tolerance's "why".
inline constexpr double kIllPosedStiffFraction = 0.01;

// The solutions' legitimate code variants, each a module built from the same
// source (solutions/CMakeLists.txt): they render every scene once more, as it
// is. "fma": contracted into fused multiply-adds; "x87": float arithmetic in
// x87 extended precision, rounded to float only where stored (a stand-in for
// code that computes in a wider type).
struct CodeVariant {
  const char* name;
  bool needs_fma;
};
inline constexpr CodeVariant kCodeVariants[] = {{"fma", true}, {"x87", false}};
// Whether this CPU can run the variant.
bool codeVariantRunsHere(const CodeVariant& variant);

// A copy of `scene` whose mesh normals and texture coordinates and whose light
// positions and spot directions are each moved by 1 to 4 ulps, up or down;
// deterministic for (scene, variant). Geometry and camera stay put: student
// code does not place vertices.
Scene perturbedScene(const Scene& scene, int variant);

// refs/envelopes/<scene>.png beside the reference; absent where the slack is 0 everywhere.
std::filesystem::path envelopeFile(const SceneEntry& entry);

// Per pixel, the largest channel difference between `reference` and any of
// `variants`, as a grey image (k/255 = k steps). Variants of another size are ignored.
Image envelopeFrom(const Image& reference, const std::vector<Image>& variants);

// Whether `outer` allows at least the slack of `inner` at every pixel (an
// empty image is no slack anywhere).
bool covers(const Image& outer, const Image& inner);

// Pixels whose slack is above `steps` (0: any slack). A pixel is stiff, its
// envelope wide, where the slack exceeds the scene's channel threshold.
long stiffPixels(const Image& envelope, int steps = 0);

// For the report: the reference dimmed to a third, with its stiff pixels
// (slack above `threshold`) in magenta, brighter where the slack is wider.
Image stiffOverlay(const Image& reference, const Image& envelope, int threshold);

// The stored envelope of a scene, or an empty image (no slack).
Image loadEnvelope(const SceneEntry& entry);

}  // namespace shadelab::grader

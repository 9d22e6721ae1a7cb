// Framework internals: students need not read this.
// The phong pipeline's first half: GL rasterizes every object's triangles into
// float targets (eye-space position, normal, barycentric weights, uv), which are
// read back so that the student's C++ can shade each pixel.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace shadelab::detail {

// One rasterized triangle: which source primitive of the mesh it came from and
// its three mesh vertex indices, in the order its barycentric weights refer to.
struct GTriangle {
  std::uint32_t primitive;
  std::array<std::uint32_t, 3> vertices;
};

// Splits a mesh's primitives into triangles along the same diagonal Mesa uses
// for glBegin: quads (v0 v1 v2 v3) into (v0 v1 v2) and (v0 v2 v3), polygons
// into a fan around v0. The split decides how smooth colors interpolate inside
// a quad (measured: a 4-color quad's gl and phong renders then agree bit for
// bit). Not when GL clips the quad at the view volume: Mesa then re-splits the
// clipped polygon, so scenes keep quads and polygons inside the view.
std::vector<GTriangle> triangulate(const Mesh& mesh);

struct GBufferSample {
  int object = -1;    // index into scene.objects, -1 = background
  int triangle = -1;  // index into triangles[object]
  Vec3 eye_position{0};
  Vec3 eye_normal{0};  // interpolated, not normalized
  Vec3 weights{0};     // perspective-correct barycentric weights
  Vec2 uv{0};
  Vec2 duv_dx{0}, duv_dy{0};  // screen-space derivatives of uv (per 2x2 quad, as GL's sampler sees them)
  bool front_facing = true;
};

// Large read-back buffers on transparent huge pages where the kernel offers
// them: the fresh pages' faults, not the copies, dominated read-back time.
struct HugePageBuffer {
  struct Free { void operator()(float* p) const; };
  static std::unique_ptr<float[], Free> allocate(std::size_t floats);
};

// The render targets, each read back only when the scene needs it.
enum GTarget { kPositionObject, kNormalTriangle, kWeights, kUvFacing, kUvDerivatives, kTargetCount };

struct GBuffer {
  int width = 0, height = 0;
  std::vector<std::vector<GTriangle>> triangles;  // per object
  // RGBA floats per target in GL's order (row 0 at the bottom), left
  // uninitialized and never zero-filled: glReadPixels writes every value.
  std::array<std::unique_ptr<float[], HugePageBuffer::Free>, kTargetCount> targets;

  GBufferSample sample(int x, int y) const;  // row 0 at the top; unread targets give defaults
};

// Normals are transformed by normal_matrix(object index): the framework's own
// inverse transpose for unlit scenes, the student's normalMatrix (EX2.10) for lit ones.
// Which targets a scene's shading reads: ids always; weights for unlit
// colors and colour material; normals and facing for lighting; uv and derivatives for textures.
std::array<bool, kTargetCount> targetsNeeded(const Scene& scene);

GBuffer rasterizeGBuffer(const GlApi& gl, const Scene& scene, const std::function<Mat3(std::size_t)>& normal_matrix);

}  // namespace shadelab::detail

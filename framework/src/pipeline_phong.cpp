// Framework internals: students need not read this.
#include "gbuffer.h"
#include "lighting_setup.h"
#include "pipelines.h"
#include "shadelab/student_error.h"

#include <algorithm>
#include <exception>
#include <thread>

namespace shadelab::detail {

namespace {

// Unlit scenes (exercise 01): the color of the pixel from the vertex colors,
// flat (the provoking vertex's) or smooth (interpolated).
Color4 unlitColor(const Ex01Table& ex, const Scene& scene, const Object& object,
                  const GTriangle& triangle, const Vec3& weights) {
  const Mesh& mesh = object.mesh;
  if (scene.shade_model == ex01::ShadeModel::Flat) {
    const int n = static_cast<int>(mesh.verticesPerPrimitive());
    const int k = ex.provokingVertex(mesh.primitive, n);
    if (k < 0 || k >= n)
      throw StudentError("EX1.7 provokingVertex", "returned " + std::to_string(k) + " for a primitive of " +
                                                      std::to_string(n) + " vertices; expected 0.." +
                                                      std::to_string(n - 1));
    const std::size_t first = mesh.primitive == PrimitiveKind::Polygon ? 0 : std::size_t(triangle.primitive) * n;
    return mesh.colors[mesh.indices[first + k]];
  }
  const auto& v = triangle.vertices;
  return ex.interpolateSmooth(mesh.colors[v[0]], mesh.colors[v[1]], mesh.colors[v[2]], weights);
}

template <typename ShadeRow>
void forEachRowInParallel(int height, const ShadeRow& shade_row) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        for (int y = t; y < height; y += threads) shade_row(y);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (auto& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace

Image renderPhongPipeline(const GlApi& gl, const Scene& original, const Implementation& impl) {
  const Scene scene = original.lighting ? withStudentNormals(original, impl.ex02()) : original;
  const Mat4 view = scene.camera.viewMatrix();
  const GBuffer g = rasterizeGBuffer(gl, scene, [&](std::size_t i) {
    const Mat4 modelview = view * scene.objects[i].transform.matrix();
    return scene.lighting ? impl.ex02().normalMatrix(modelview) : glm::transpose(glm::inverse(Mat3(modelview)));
  });
  const std::vector<Light> lights = eyeSpaceLights(scene);
  Image image(scene.width, scene.height, scene.background);
  forEachRowInParallel(scene.height, [&](int y) {
    for (int x = 0; x < scene.width; ++x) {
      const GBufferSample s = g.sample(x, y);
      if (s.object < 0) continue;
      const Object& object = scene.objects[s.object];
      image.set(x, y, scene.lighting
                          ? impl.ex02().shade({s.eye_position, s.eye_normal, s.front_facing}, object.material, lights,
                                              scene.light_model, scene.specular_model)
                          : unlitColor(impl.ex01(), scene, object, g.triangles[s.object][s.triangle], s.weights));
    }
  });
  return image;
}

}  // namespace shadelab::detail

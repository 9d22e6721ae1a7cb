// Framework internals: students need not read this.
#include "shadelab/render.h"

#include "framebuffer.h"
#include "framework_lighting.h"
#include "pipelines.h"

#include <chrono>
#include <cmath>
#include <ctime>

namespace shadelab {

namespace {
double processCpuMilliseconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}
}  // namespace

RenderResult renderScene(const Scene& scene, const Implementation& impl) {
  auto context = createHeadlessContext();
  RenderResult result;
  result.gl = context->info();
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = processCpuMilliseconds();
  switch (scene.pipeline) {
    case Pipeline::Gl:
      result.image = detail::renderGlPipeline(
          context->gl(), usesLooks(scene) ? detail::withLookMaterials(scene, impl.ex02(), result.looks) : scene, impl,
          result.gl_errors);
      break;
    case Pipeline::Phong:
      result.image = detail::renderPhongPipeline(context->gl(), scene, impl);
      result.numeric = findNumericIssues(result.image);
      quantizeToUnorm8(result.image);  // what an 8-bit framebuffer would hold
      break;
    case Pipeline::Gouraud:
      result.image = detail::renderGouraudPipeline(context->gl(), scene, impl);
      break;
  }
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.cpu_milliseconds = processCpuMilliseconds() - cpu_start;
  return result;
}

void warmUpRenderer() {
  auto context = createHeadlessContext();
  const GlApi& gl = context->gl();
  detail::Framebuffer fb(gl, 256, 256, GL_RGBA8, 1);
  gl.glViewport(0, 0, 256, 256);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glBegin(GL_TRIANGLES);  // as many vertices as a sphere scene sends, so its buffers grow once here
  for (int i = 0; i < 4096; ++i) {
    const float x = float(i % 64) / 32 - 1, y = float(i / 64) / 32 - 1;
    gl.glColor4f(1, 0, 0, 1), gl.glVertex2f(x, y);
    gl.glColor4f(0, 1, 0, 1), gl.glVertex2f(x + 0.03f, y);
    gl.glColor4f(0, 0, 1, 1), gl.glVertex2f(x, y + 0.03f);
  }
  gl.glEnd();
  (void)fb.read(0);
}

NumericIssues findNumericIssues(const Image& image) {
  // Below -half an 8-bit step: GL's interpolated barycentric weights can be a
  // few ulps below 0 on triangle edges, which is no fault of the student's.
  constexpr float kNegative = -0.5f / 255.0f;
  NumericIssues n;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      bool bad = false;
      for (int c = 0; c < 4; ++c) {
        if (std::isnan(p[c])) ++n.nan, bad = true;
        else if (std::isinf(p[c])) ++n.inf, bad = true;
        else if (p[c] < kNegative) ++n.negative, bad = true;
      }
      if (bad && n.first_x < 0) n.first_x = x, n.first_y = y;
    }
  return n;
}

}  // namespace shadelab

// Framework internals: students need not read this.
#include "shadelab/render.h"

#include "pipelines.h"

#include <chrono>

namespace shadelab {

RenderResult renderScene(const Scene& scene, const Implementation& impl) {
  auto context = createHeadlessContext();
  RenderResult result;
  result.gl = context->info();
  const auto start = std::chrono::steady_clock::now();
  switch (scene.pipeline) {
    case Pipeline::Gl:
      result.image = detail::renderGlPipeline(context->gl(), scene, impl, result.gl_errors);
      break;
    case Pipeline::Phong:
      result.image = detail::renderPhongPipeline(context->gl(), scene, impl);
      quantizeToUnorm8(result.image);  // what an 8-bit framebuffer would hold
      break;
    case Pipeline::Gouraud:
      result.image = detail::renderGouraudPipeline(context->gl(), scene, impl);
      break;
  }
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab

// Framework internals: students need not read this.
#include "framebuffer.h"
#include "lighting_setup.h"
#include "pipelines.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::detail {

namespace {
void drawObject(const Ex01Table& ex, const Object& object) {
  switch (object.draw) {
    case GlDraw::Parallelogram: {
      const float rgb[3] = {object.color.r, object.color.g, object.color.b};
      ex.drawParallelogram(rgb);
      break;
    }
    case GlDraw::ColoredMesh3f: ex.drawColoredMesh3f(object.mesh); break;
    case GlDraw::ColoredMesh3ub: ex.drawColoredMesh3ub(object.mesh); break;
  }
}
// Lit scenes: the student's GL track sets the lighting state (lights with the
// view on the modelview stack, so GL moves them into eye space) and draws.
void drawLit(const GlApi& gl, const Scene& scene, const Ex02Table& ex, const Mat4& view) {
  ex.enableLighting(static_cast<int>(scene.lights.size()));
  ex.setLightModel(scene.light_model);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadMatrixf(glm::value_ptr(view));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) ex.setLight(static_cast<int>(i), scene.lights[i]);
  for (const Object& object : scene.objects) {
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
    ex.setMaterial(object.material);
    ex.drawLitMesh(object.mesh);
  }
}

}  // namespace

Image renderGlPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl,
                       std::vector<std::string>& gl_errors) {
  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA8, 1);
  beginFrame(gl, scene);
  // Smooth is GL's default; only a flat scene needs the student's glShadeModel.
  if (scene.shade_model == ex01::ShadeModel::Flat) impl.ex01().setShadeModel(ex01::ShadeModel::Flat);
  const Mat4 view = scene.camera.viewMatrix();
  if (scene.lighting) {
    drawLit(gl, withStudentNormals(scene, impl.ex02()), impl.ex02(), view);
  } else {
    for (const Object& object : scene.objects) {
      gl.glMatrixMode(GL_MODELVIEW);
      gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
      gl.glColor4f(object.color.r, object.color.g, object.color.b, object.color.a);
      drawObject(impl.ex01(), object);
    }
  }
  gl.glFinish();
  gl_errors = drainGlErrors(gl);
  return fb.read(0);
}

}  // namespace shadelab::detail

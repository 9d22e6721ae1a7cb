// Framework internals: students need not read this.
// The gouraud pipeline: the student's shade() runs once per vertex on the CPU;
// the colors are drawn with lighting off and GL interpolates them, which is
// exactly what fixed-function lighting does (docs/architecture.md §3).
#include "framebuffer.h"
#include "lighting_setup.h"
#include "pipelines.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::detail {

namespace {

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

void submit(const GlApi& gl, const Mesh& mesh, const std::vector<Color4>& colors) {
  gl.glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    gl.glColor4fv(&colors[i][0]);
    gl.glVertex3fv(&mesh.positions[i][0]);
  }
  gl.glEnd();
}

}  // namespace

Image renderGouraudPipeline(const GlApi& gl, const Scene& original, const Implementation& impl) {
  const Ex02Table& ex = impl.ex02();
  const Scene scene = withStudentNormals(original, ex);
  const std::vector<Light> lights = eyeSpaceLights(scene);

  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA8, 1);
  beginFrame(gl, scene);
  gl.glShadeModel(scene.shade_model == ex01::ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
  const Mat4 view = scene.camera.viewMatrix();

  for (const Object& object : scene.objects) {
    const Mat4 modelview = view * object.transform.matrix();
    gl.glLoadMatrixf(glm::value_ptr(modelview));
    const Mat3 normal_matrix = normalMatrixFor(modelview, ex);
    const Mesh& mesh = object.mesh;
    auto shadeAll = [&](bool front_facing) {
      std::vector<Color4> colors(mesh.positions.size());
      for (std::size_t v = 0; v < colors.size(); ++v) {
        const Vec4 eye = modelview * Vec4(mesh.positions[v], 1.0f);
        const Vec3 normal = mesh.normals.empty() ? Vec3(0, 0, 1) : mesh.normals[v];
        colors[v] = ex.shade({Vec3(eye) / eye.w, normal_matrix * normal, front_facing}, object.material, lights,
                             scene.light_model, scene.specular_model);
      }
      return colors;
    };
    if (!scene.light_model.two_side) {
      submit(gl, mesh, shadeAll(true));
      continue;
    }
    // Two-sided: GL picks the front or back color per primitive by its facing;
    // culling each side in turn draws exactly those primitives with those colors.
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    submit(gl, mesh, shadeAll(true));
    gl.glCullFace(GL_FRONT);
    submit(gl, mesh, shadeAll(false));
    gl.glDisable(GL_CULL_FACE);
  }
  gl.glFinish();
  checkGl(gl, "drawing the gouraud pipeline");
  return fb.read(0);
}

}  // namespace shadelab::detail

// Framework internals: students need not read this.
// The gouraud pipeline: the student's shade() runs once per vertex on the CPU;
// the colors are drawn with lighting off and GL interpolates them, which is
// exactly what fixed-function lighting does (docs/architecture.md §3). With
// fog, the student's fog functions blend each vertex's color (per-vertex fog,
// which GL 2.1 allows; Mesa fogs per pixel, docs/gl-numerics.md §7).
#include "fog_apply.h"
#include "framebuffer.h"
#include "lighting_setup.h"
#include "mesh_submit.h"
#include "pipelines.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::detail {

Image renderGouraudPipeline(const GlApi& gl, const Scene& original, const Implementation& impl) {
  const Ex02Table& ex = impl.ex02();
  // An unlit (fog) scene calls none of exercise 02.
  const Scene scene = original.lighting ? withStudentNormals(original, ex) : original;
  const std::vector<Light> lights = eyeSpaceLights(scene);

  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA8, 1);
  beginFrame(gl, scene);
  gl.glShadeModel(scene.shade_model == ex01::ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
  const Mat4 view = scene.camera.viewMatrix();
  const bool color_material = usesColorMaterial(scene);

  for (const Object& object : scene.objects) {
    const Mat4 modelview = view * object.transform.matrix();
    gl.glLoadMatrixf(glm::value_ptr(modelview));
    const Mat3 normal_matrix = scene.lighting ? normalMatrixFor(modelview, ex) : Mat3(1);
    const Mesh& mesh = object.mesh;
    auto shadeAll = [&](bool front_facing) {
      std::vector<Color4> colors(mesh.positions.size());
      for (std::size_t v = 0; v < colors.size(); ++v) {
        const Vec4 eye = modelview * Vec4(mesh.positions[v], 1.0f);
        const Vec3 normal = mesh.normals.empty() ? Vec3(0, 0, 1) : mesh.normals[v];
        const Color4 vertex_color = mesh.colors.empty() ? object.color : mesh.colors[v];
        colors[v] = !scene.lighting ? vertex_color
                                    : ex.shade({Vec3(eye) / eye.w, normal_matrix * normal, front_facing},
                                               color_material ? ex.colorMaterial(object.material, vertex_color,
                                                                                 colorMaterialOf(object))
                                                              : object.material,
                                               lights, scene.light_model, scene.specular_model);
        if (scene.fog) colors[v] = fogged(impl.ex04(), *scene.fog, Vec3(eye) / eye.w, colors[v]);
      }
      return colors;
    };
    if (!scene.lighting || !scene.light_model.two_side) {
      const std::vector<Color4> colors = shadeAll(true);
      submitMesh(gl, mesh, {.colors = &colors});
      continue;
    }
    // Two-sided: GL picks the front or back color per primitive by its facing;
    // culling each side in turn draws exactly those primitives with those colors.
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    const std::vector<Color4> front = shadeAll(true), back = shadeAll(false);
    submitMesh(gl, mesh, {.colors = &front});
    gl.glCullFace(GL_FRONT);
    submitMesh(gl, mesh, {.colors = &back});
    gl.glDisable(GL_CULL_FACE);
  }
  gl.glFinish();
  checkGl(gl, "drawing the gouraud pipeline");
  return fb.read(0);
}

}  // namespace shadelab::detail

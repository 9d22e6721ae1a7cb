// Framework internals: students need not read this.
#include "framework_lighting.h"

#include "mesh_submit.h"
#include "scene_reader.h"
#include "shadelab/scene_names.h"
#include "shadelab/student_error.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string>

namespace shadelab::detail {

namespace {

// "" when the material keeps EX2.18's contract, else what breaks it.
std::string contractBreach(const Material& m) {
  const std::pair<const char*, const Color4*> colours[] = {
      {"ambient", &m.ambient}, {"diffuse", &m.diffuse}, {"specular", &m.specular}, {"emission", &m.emission}};
  for (const auto& [name, c] : colours)
    for (int i = 0; i < 4; ++i)
      if (!((*c)[i] >= 0 && (*c)[i] <= 1))
        return std::string(name) + " component " + std::to_string(i) + " is " + shortNumber((*c)[i]) +
               "; colours are in [0, 1]";
  if (!(m.shininess >= 0 && m.shininess <= 128))
    return "shininess is " + shortNumber(m.shininess) + "; GL accepts [0, 128] (glMaterialf refuses the rest)";
  return "";
}

}  // namespace

Scene withLookMaterials(const Scene& scene, const Ex02Table& ex, std::vector<LookMaterial>& looks) {
  Scene copy = scene;
  for (Object& object : copy.objects) {
    if (!object.look) continue;
    auto known = std::find_if(looks.begin(), looks.end(), [&](const LookMaterial& l) { return l.look == *object.look; });
    if (object.look_trial) {  // the viewer's sliders: drawn as given, reported like the student's
      object.material = *object.look_trial;
      if (known == looks.end()) looks.push_back({*object.look, object.material});
      continue;
    }
    if (known == looks.end()) {
      const Material m = ex.lookMaterial(*object.look);
      const std::string name(scene_names::nameOf(scene_names::kMaterialLooks, *object.look));
      if (const std::string breach = contractBreach(m); !breach.empty())
        throw StudentError("EX2.18 lookMaterial", "returned for " + name + " a material whose " + breach);
      known = looks.insert(looks.end(), {*object.look, m});
    }
    object.material = known->material;
  }
  return copy;
}

void drawFrameworkLit(const GlApi& gl, const Scene& scene, const Mat4& view) {
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_NORMALIZE);
  const LightModel& model = scene.light_model;
  gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient[0]);
  gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadMatrixf(glm::value_ptr(view));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    const GLenum id = GL_LIGHT0 + GLenum(i);
    gl.glEnable(id);
    gl.glLightfv(id, GL_POSITION, &light.position[0]);
    gl.glLightfv(id, GL_AMBIENT, &light.ambient[0]);
    gl.glLightfv(id, GL_DIFFUSE, &light.diffuse[0]);
    gl.glLightfv(id, GL_SPECULAR, &light.specular[0]);
    gl.glLightfv(id, GL_SPOT_DIRECTION, &light.spot_direction[0]);
    gl.glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
    gl.glLightf(id, GL_SPOT_CUTOFF, light.spot_cutoff);
    gl.glLightf(id, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
    gl.glLightf(id, GL_LINEAR_ATTENUATION, light.linear_attenuation);
    gl.glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
  }
  for (const Object& object : scene.objects) {
    gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
    const Material& m = object.material;
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient[0]);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse[0]);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular[0]);
    gl.glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission[0]);
    gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
    submitMesh(gl, object.mesh, {.normals = true});
  }
}

}  // namespace shadelab::detail

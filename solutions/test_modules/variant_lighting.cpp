// A correct exercise 02 written differently from the solutions (a legitimate
// variant, tests/e2e/variants_test.cpp): normalising by a reciprocal multiply,
// glm::reflect, glm::inverseTranspose, glm::radians, attenuation in Horner
// form, colour material from tables. It must score full marks on every scene.
#include "shadelab/api/ex02_lighting.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace shadelab::ex02 {

// Each solution file stands alone (it compiles when submitted as is): its
// helpers live here, not in a shared header.
namespace {

// The glBegin mode of a mesh's primitive kind.
GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}


}  // namespace

namespace {

// normalize() that leaves a zero vector at zero instead of making NaNs.
Vec3 safeNormalize(const Vec3& v) {
  const float length2 = glm::dot(v, v);
  return length2 > 0.0f ? v * (1.0f / std::sqrt(length2)) : Vec3(0.0f);
}

// x^s for x >= 0, with 0^0 = 1 (GL's limit for shininess 0).
float power(float x, float s) { return s == 0.0f ? 1.0f : std::pow(x, s); }

}  // namespace

Vec3 reflect(const Vec3& l, const Vec3& n) {
  return glm::reflect(-l, n);
}

float lambert(const Vec3& n, const Vec3& l) { return std::max(glm::dot(n, l), 0.0f); }

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f) ) return 0.0f;
  return power(std::max(glm::dot(reflect(l, n), v), 0.0f), shininess);
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f) ) return 0.0f;
  const Vec3 h = safeNormalize(l + v);
  return power(std::max(glm::dot(n, h), 0.0f), shininess);
}

float distanceAttenuation(float d, float k0, float k1, float k2) { return 1.0f / (k0 + d * (k1 + k2 * d)); }

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent, float cutoff_degrees) {
  if (cutoff_degrees == 180.0f) return 1.0f;
  const float c = glm::dot(light_to_point, safeNormalize(spot_direction));
  const float cutoff_radians = glm::radians(cutoff_degrees);
  if (!(c >= std::cos(cutoff_radians))) return 0.0f;
  return power(std::max(c, 0.0f), exponent);
}

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  Vec3 n = safeNormalize(point.normal);
  if (model.two_side && !point.front_facing) n = -n;
  const Vec3 v = model.local_viewer ? safeNormalize(-point.position) : Vec3(0, 0, 1);
  const Vec3 scene_color = Vec3(m.emission) + Vec3(m.ambient) * Vec3(model.ambient);
  Vec3 c = scene_color;
  for (const Light& light : lights) {
    Vec3 l;
    float factor = 1.0f;  // attenuation x spot
    if (light.position.w == 0.0f) {
      l = safeNormalize(Vec3(light.position));
    } else {
      const Vec3 to_light = Vec3(light.position) / light.position.w - point.position;
      const float d = std::sqrt(glm::dot(to_light, to_light));
      l = safeNormalize(to_light);
      factor = distanceAttenuation(d, light.constant_attenuation, light.linear_attenuation,
                                   light.quadratic_attenuation) *
               spotlightFactor(-l, light.spot_direction, light.spot_exponent, light.spot_cutoff);
    }
    const float diffuse = lambert(n, l);
    const bool blinn = specular == SpecularModel::Blinn;
    const float spec = blinn ? blinnSpecular(n, l, v, m.shininess) : phongSpecular(n, l, v, m.shininess);
    Vec3 terms = Vec3(m.ambient) * Vec3(light.ambient) + diffuse * Vec3(m.diffuse) * Vec3(light.diffuse) +
                 spec * Vec3(m.specular) * Vec3(light.specular);
    c += factor * terms;
  }
  c = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
  return {c, std::clamp(m.diffuse.a, 0.0f, 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  return safeNormalize(glm::cross(p1 - p0, p2 - p0));
}

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size(), Vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const Vec3 weighted = glm::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    sums[i0] += weighted;
    sums[i1] += weighted;
    sums[i2] += weighted;
  }
  for (Vec3& n : sums) n = safeNormalize(n);
  return sums;
}

Mat3 normalMatrix(const Mat4& modelview) {
  return glm::inverseTranspose(Mat3(modelview));
}

void enableLighting(int light_count) {
  glEnable(GL_LIGHTING);
  for (int i = 0; i < light_count; ++i) glEnable(GL_LIGHT0 + i);
  glEnable(GL_NORMALIZE);
}

void setLightModel(const LightModel& model) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient[0]);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
}

void setLight(int index, const Light& light) {
  const GLenum id = GL_LIGHT0 + index;
  glLightfv(id, GL_POSITION, &light.position[0]);
  glLightfv(id, GL_AMBIENT, &light.ambient[0]);
  glLightfv(id, GL_DIFFUSE, &light.diffuse[0]);
  glLightfv(id, GL_SPECULAR, &light.specular[0]);
  glLightfv(id, GL_SPOT_DIRECTION, &light.spot_direction[0]);
  glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
  glLightf(id, GL_SPOT_CUTOFF, light.spot_cutoff);
  glLightf(id, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
  glLightf(id, GL_LINEAR_ATTENUATION, light.linear_attenuation);
  glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
}

void setMaterial(const Material& m) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission[0]);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

void drawLitMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    const Vec3& n = mesh.normals[i];
    glNormal3f(n.x, n.y, n.z);
    const Vec3& p = mesh.positions[i];
    glVertex3f(p.x, p.y, p.z);
  }
  glEnd();
}


// Colour material as a table of which fields a mode tracks, and a loop.
Material colorMaterial(const Material& material, const Color4& color, ColorMaterialMode mode) {
  Material result = material;
  Color4* fields[] = {&result.ambient, &result.diffuse, &result.specular, &result.emission};
  const bool ambient = mode == ColorMaterialMode::Ambient || mode == ColorMaterialMode::AmbientAndDiffuse;
  const bool diffuse = mode == ColorMaterialMode::Diffuse || mode == ColorMaterialMode::AmbientAndDiffuse;
  const bool tracked[] = {ambient, diffuse, mode == ColorMaterialMode::Specular, mode == ColorMaterialMode::Emission};
  for (int i = 0; i < 4; ++i)
    if (tracked[i]) *fields[i] = color;
  return result;
}

void setColorMaterial(ColorMaterialMode mode) {
  static const GLenum kParameter[] = {0, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
  const GLenum parameter = kParameter[static_cast<int>(mode)];
  if (parameter == 0) {
    glDisable(GL_COLOR_MATERIAL);
  } else {
    glColorMaterial(GL_FRONT_AND_BACK, parameter);
    glEnable(GL_COLOR_MATERIAL);
  }
}

// EX2.18, another good answer to the materials practical: the lecture's table
// with other proportions (a darker gold, a higher shininess), not the targets'.
Material lookMaterial(MaterialLook look) {
  const auto k = [](Color4 c, float s) { return Color4{s * c.r, s * c.g, s * c.b, 1}; };
  const Color4 gold{1.0f, 0.8f, 0.36f, 1}, silver{0.92f, 0.93f, 0.96f, 1}, red{0.85f, 0.1f, 0.08f, 1},
      white{0.96f, 0.96f, 0.96f, 1}, clay{0.75f, 0.45f, 0.3f, 1}, grey{1, 1, 1, 1};
  switch (look) {
    case MaterialLook::Gold: return {k(gold, 0.08f), k(gold, 0.25f), k(gold, 0.6f), {0, 0, 0, 1}, 64};
    case MaterialLook::Silver: return {k(silver, 0.08f), k(silver, 0.28f), k(silver, 0.6f), {0, 0, 0, 1}, 80};
    case MaterialLook::RedPlastic: return {k(red, 0.1f), k(red, 0.6f), k(grey, 0.25f), {0, 0, 0, 1}, 25};
    case MaterialLook::WhitePlastic: return {k(white, 0.1f), k(white, 0.5f), k(grey, 0.32f), {0, 0, 0, 1}, 36};
    case MaterialLook::Clay: return {k(clay, 0.1f), k(clay, 0.8f), {0, 0, 0, 1}, {0, 0, 0, 1}, 0};
  }
  return {};
}

}  // namespace shadelab::ex02

// A correct exercise 02 written with fused multiply-adds (a legitimate variant,
// tests/e2e/variants_test.cpp): dot and cross products, the reflection, the
// attenuation polynomial (Horner) and the lighting sums are std::fma chains,
// one rounding per multiply-add instead of two; the normal matrix is the
// cofactor matrix (columns b x c, c x a, a x b) over the determinant, which is
// the inverse transpose; the GL track sets the same state in another order.
// A compiler may contract a*b + c into an fma on its own (-ffp-contract), so
// this is code a student can hand in without knowing: it must score full marks
// on every scene.
#include "shadelab/api/ex02_lighting.h"

#include <glm/gtc/type_ptr.hpp>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace shadelab::ex02 {

// Each file stands alone (it compiles when submitted as is): its helpers live
// here, not in a shared header.
namespace {

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

float dot3(const Vec3& a, const Vec3& b) { return std::fma(a.x, b.x, std::fma(a.y, b.y, a.z * b.z)); }

// a*b - c*d with the first product unrounded.
float productDifference(float a, float b, float c, float d) { return std::fma(a, b, -(c * d)); }

Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {productDifference(a.y, b.z, a.z, b.y), productDifference(a.z, b.x, a.x, b.z),
          productDifference(a.x, b.y, a.y, b.x)};
}

// a * b + c per component.
Vec3 fma3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {std::fma(a.x, b.x, c.x), std::fma(a.y, b.y, c.y), std::fma(a.z, b.z, c.z)};
}
Vec3 fma3(float a, const Vec3& b, const Vec3& c) { return fma3(Vec3(a), b, c); }

// Unit vector along v; the zero vector stays zero.
Vec3 unitOrZero(const Vec3& v) {
  const float length2 = dot3(v, v);
  return length2 > 0.0f ? v / std::sqrt(length2) : Vec3(0.0f);
}

// x^s for x >= 0; shininess 0 means 1 (pow(0, 0) = 1).
float raise(float x, float s) { return s == 0.0f ? 1.0f : std::pow(x, s); }

}  // namespace

Vec3 reflect(const Vec3& l, const Vec3& n) { return fma3(2.0f * dot3(n, l), n, -l); }

float lambert(const Vec3& n, const Vec3& l) { return std::max(dot3(n, l), 0.0f); }

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(dot3(n, l) > 0.0f)) return 0.0f;
  return raise(std::max(dot3(reflect(l, n), v), 0.0f), shininess);
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(dot3(n, l) > 0.0f)) return 0.0f;
  return raise(std::max(dot3(n, unitOrZero(l + v)), 0.0f), shininess);
}

float distanceAttenuation(float d, float k0, float k1, float k2) {
  return 1.0f / std::fma(std::fma(k2, d, k1), d, k0);
}

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent, float cutoff_degrees) {
  if (cutoff_degrees == 180.0f) return 1.0f;
  const float c = dot3(light_to_point, unitOrZero(spot_direction));
  if (!(c >= std::cos(cutoff_degrees * (3.14159265358979323846f / 180.0f)))) return 0.0f;
  return raise(std::max(c, 0.0f), exponent);
}

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  Vec3 n = unitOrZero(point.normal);
  if (model.two_side && !point.front_facing) n = -n;
  const Vec3 v = model.local_viewer ? unitOrZero(-point.position) : Vec3(0, 0, 1);
  Vec3 c = fma3(Vec3(m.ambient), Vec3(model.ambient), Vec3(m.emission));
  for (const Light& light : lights) {
    Vec3 l;
    float factor = 1.0f;  // attenuation x spot
    if (light.position.w == 0.0f) {
      l = unitOrZero(Vec3(light.position));
    } else {
      const Vec3 to_light = Vec3(light.position) / light.position.w - point.position;
      l = unitOrZero(to_light);
      factor = distanceAttenuation(std::sqrt(dot3(to_light, to_light)), light.constant_attenuation,
                                   light.linear_attenuation, light.quadratic_attenuation) *
               spotlightFactor(-l, light.spot_direction, light.spot_exponent, light.spot_cutoff);
    }
    const float diffuse = lambert(n, l);
    const float spec = specular == SpecularModel::Blinn ? blinnSpecular(n, l, v, m.shininess)
                                                        : phongSpecular(n, l, v, m.shininess);
    const Vec3 ambient_term = Vec3(m.ambient) * Vec3(light.ambient);
    const Vec3 with_diffuse = fma3(diffuse, Vec3(m.diffuse) * Vec3(light.diffuse), ambient_term);
    const Vec3 terms = fma3(spec, Vec3(m.specular) * Vec3(light.specular), with_diffuse);
    c = fma3(factor, terms, c);
  }
  c = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
  return {c, std::clamp(m.diffuse.a, 0.0f, 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) { return unitOrZero(cross3(p1 - p0, p2 - p0)); }

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size(), Vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const Vec3& p0 = mesh.positions[i0];
    const Vec3 area_weighted = cross3(mesh.positions[i1] - p0, mesh.positions[i2] - p0);
    sums[i0] += area_weighted;
    sums[i1] += area_weighted;
    sums[i2] += area_weighted;
  }
  for (Vec3& sum : sums) sum = unitOrZero(sum);
  return sums;
}

// With columns a, b, c: inverse(M) has rows (b x c, c x a, a x b) / det, so its
// transpose has them as columns.
Mat3 normalMatrix(const Mat4& modelview) {
  const Vec3 a(modelview[0]), b(modelview[1]), c(modelview[2]);
  const Vec3 bc = cross3(b, c), ca = cross3(c, a), ab = cross3(a, b);
  const float det = dot3(a, bc);
  return Mat3(bc / det, ca / det, ab / det);
}

// ---- GL track: GL lights in float whatever C++ does. Here the state is set in
// another order (each parameter is independent of the others; the position and
// the spot axis both take the modelview current at the call, the same for all).

void enableLighting(int light_count) {
  glEnable(GL_NORMALIZE);
  for (int i = light_count - 1; i >= 0; --i) glEnable(GL_LIGHT0 + i);
  glEnable(GL_LIGHTING);
}

void setLightModel(const LightModel& model) {
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? 1 : 0);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? 1 : 0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(model.ambient));
}

void setLight(int index, const Light& light) {
  const GLenum id = GL_LIGHT0 + index;
  glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
  glLightf(id, GL_LINEAR_ATTENUATION, light.linear_attenuation);
  glLightf(id, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
  glLightf(id, GL_SPOT_CUTOFF, light.spot_cutoff);
  glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
  glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(light.spot_direction));
  glLightfv(id, GL_SPECULAR, glm::value_ptr(light.specular));
  glLightfv(id, GL_DIFFUSE, glm::value_ptr(light.diffuse));
  glLightfv(id, GL_AMBIENT, glm::value_ptr(light.ambient));
  glLightfv(id, GL_POSITION, glm::value_ptr(light.position));
}

void setMaterial(const Material& m) {
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(m.emission));
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(m.specular));
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(m.diffuse));
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(m.ambient));
}

void drawLitMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
    const auto i = mesh.indices[k];
    glNormal3f(mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
    glVertex3f(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
  }
  glEnd();
}

// Colour material, field by field with the conditional operator.
Material colorMaterial(const Material& m, const Color4& c, ColorMaterialMode mode) {
  using M = ColorMaterialMode;
  Material out;
  out.ambient = (mode == M::Ambient || mode == M::AmbientAndDiffuse) ? c : m.ambient;
  out.diffuse = (mode == M::Diffuse || mode == M::AmbientAndDiffuse) ? c : m.diffuse;
  out.specular = mode == M::Specular ? c : m.specular;
  out.emission = mode == M::Emission ? c : m.emission;
  out.shininess = m.shininess;
  return out;
}

void setColorMaterial(ColorMaterialMode mode) {
  using M = ColorMaterialMode;
  if (mode == M::None) return glDisable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, mode == M::Ambient    ? GL_AMBIENT
                                     : mode == M::Diffuse  ? GL_DIFFUSE
                                     : mode == M::Specular ? GL_SPECULAR
                                     : mode == M::Emission ? GL_EMISSION
                                                           : GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

// EX2.18, a third good answer to the materials practical: each look from a
// base colour and three weights, the specular of a metal tinted by its colour.
Material lookMaterial(MaterialLook look) {
  struct Recipe { float r, g, b, ambient, diffuse, specular, shininess; bool metal; };
  const Recipe recipe = look == MaterialLook::Gold         ? Recipe{1.0f, 0.78f, 0.31f, 0.1f, 0.32f, 0.55f, 55, true}
                        : look == MaterialLook::Silver     ? Recipe{0.9f, 0.91f, 0.94f, 0.1f, 0.3f, 0.58f, 90, true}
                        : look == MaterialLook::RedPlastic ? Recipe{0.9f, 0.1f, 0.1f, 0.1f, 0.55f, 0.3f, 20, false}
                        : look == MaterialLook::WhitePlastic ? Recipe{0.93f, 0.93f, 0.93f, 0.1f, 0.6f, 0.28f, 30, false}
                                                             : Recipe{0.72f, 0.44f, 0.3f, 0.08f, 0.88f, 0, 0, false};
  const auto part = [&](float weight, bool coloured) {
    return coloured ? Color4{weight * recipe.r, weight * recipe.g, weight * recipe.b, 1} : Color4{weight, weight, weight, 1};
  };
  return {part(recipe.ambient, true), part(recipe.diffuse, true), part(recipe.specular, recipe.metal), {0, 0, 0, 1},
          recipe.shininess};
}

}  // namespace shadelab::ex02

// A correct exercise 02 that reaches the same numbers along other vectors and
// other orders of summation (a legitimate variant, tests/e2e/variants_test.cpp):
//   - Phong's r_l.v is computed as r_v.l (the view vector reflected instead of
//     the light: both are 2(n.l)(n.v) - l.v);
//   - Blinn's n.h is n.(l + v) divided once by |l + v|, the half vector never
//     normalized; the spot cosine divides by |axis| instead of normalizing it;
//   - shade()'s attenuation takes d^2 from the squared distance, not from sqrt(d^2)^2;
//   - shade() sums the lights last to first into separate ambient, diffuse and
//     specular sums, factors the material colors out of them
//     (m_a (A + sum f L_a) + m_d sum ... + m_s sum ...) and adds the emission last;
//   - face normals are crossed at another corner ((p2 - p1) x (p0 - p1)), each
//     corner's smooth normal from its own corner, the normal matrix is
//     inverse(transpose(M));
//   - the GL track passes every light and material parameter by pointer.
// Each is an identity of real arithmetic; only float rounding differs, so it must
// score full marks on every scene.
#include "shadelab/api/ex02_lighting.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <utility>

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

// |v|, and v / |v| with the zero vector left at zero.
float length(const Vec3& v) { return std::sqrt(glm::dot(v, v)); }
Vec3 direction(const Vec3& v) {
  const float len = length(v);
  return len > 0.0f ? v / len : Vec3(0.0f);
}

// x^s for x >= 0; shininess 0 means 1 (pow(0, 0) = 1).
float raise(float x, float s) { return s == 0.0f ? 1.0f : std::pow(x, s); }

// 1 / (k0 + k1 d + k2 d^2), given d and d^2 separately (shade() has d^2 before d).
float attenuation(float d, float d2, float k0, float k1, float k2) { return 1.0f / (k2 * d2 + k1 * d + k0); }

// (p1 - p0) x (p2 - p0) computed at the corner p1: the same vector for a
// counter-clockwise (p0, p1, p2), as every corner of a triangle gives.
Vec3 areaNormalAt(const Vec3& corner, const Vec3& next, const Vec3& previous) {
  return glm::cross(next - corner, previous - corner);
}

}  // namespace

Vec3 reflect(const Vec3& l, const Vec3& n) { return n * (2.0f * glm::dot(n, l)) - l; }

float lambert(const Vec3& n, const Vec3& l) {
  const float nl = glm::dot(n, l);
  return nl > 0.0f ? nl : 0.0f;
}

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f)) return 0.0f;
  const float rv = glm::dot(reflect(v, n), l);  // = reflect(l, n) . v
  return raise(rv > 0.0f ? rv : 0.0f, shininess);
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f)) return 0.0f;
  const Vec3 sum = l + v;
  const float sum_length = length(sum);
  const float nh = sum_length > 0.0f ? glm::dot(n, sum) / sum_length : 0.0f;
  return raise(nh > 0.0f ? nh : 0.0f, shininess);
}

// Not attenuation(d, d * d, ...): d * d overflows to Inf from d = 1.8e19 on, and
// k2 = 0 times Inf is NaN where the contract gives 1 / (k0 + k1 d).
float distanceAttenuation(float d, float k0, float k1, float k2) { return 1.0f / (k0 + d * k1 + d * (d * k2)); }

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent, float cutoff_degrees) {
  if (cutoff_degrees == 180.0f) return 1.0f;
  const float axis_length = length(spot_direction);
  const float c = axis_length > 0.0f ? glm::dot(light_to_point, spot_direction) / axis_length : 0.0f;
  if (!(c >= std::cos(glm::radians(cutoff_degrees)))) return 0.0f;
  return raise(std::max(c, 0.0f), exponent);
}

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  const float side = model.two_side && !point.front_facing ? -1.0f : 1.0f;
  const Vec3 n = side * direction(point.normal);
  const Vec3 v = model.local_viewer ? direction(-point.position) : Vec3(0, 0, 1);
  Vec3 ambient_light = Vec3(model.ambient), diffuse_light(0.0f), specular_light(0.0f);
  for (auto light = lights.rbegin(); light != lights.rend(); ++light) {
    Vec3 l;
    float factor = 1.0f;  // attenuation x spot
    if (light->position.w == 0.0f) {
      l = direction(Vec3(light->position));
    } else {
      const Vec3 to_light = Vec3(light->position) / light->position.w - point.position;
      const float d2 = glm::dot(to_light, to_light), d = std::sqrt(d2);
      l = direction(to_light);
      factor = attenuation(d, d2, light->constant_attenuation, light->linear_attenuation,
                           light->quadratic_attenuation) *
               spotlightFactor(-l, light->spot_direction, light->spot_exponent, light->spot_cutoff);
    }
    const float spec = specular == SpecularModel::Blinn ? blinnSpecular(n, l, v, m.shininess)
                                                        : phongSpecular(n, l, v, m.shininess);
    ambient_light += factor * Vec3(light->ambient);
    diffuse_light += (factor * lambert(n, l)) * Vec3(light->diffuse);
    specular_light += (factor * spec) * Vec3(light->specular);
  }
  const Vec3 c = Vec3(m.ambient) * ambient_light + Vec3(m.diffuse) * diffuse_light +
                 Vec3(m.specular) * specular_light + Vec3(m.emission);
  return {glm::min(glm::max(c, Vec3(0.0f)), Vec3(1.0f)), std::min(std::max(m.diffuse.a, 0.0f), 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) { return direction(areaNormalAt(p1, p2, p0)); }

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size(), Vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (std::size_t k = 0; k < 3; ++k) {  // each corner adds the triangle's normal seen from itself
      const auto corner = mesh.indices[t + k];
      const auto next = mesh.indices[t + (k + 1) % 3], previous = mesh.indices[t + (k + 2) % 3];
      sums[corner] += areaNormalAt(mesh.positions[corner], mesh.positions[next], mesh.positions[previous]);
    }
  }
  for (Vec3& sum : sums) sum = direction(sum);
  return sums;
}

Mat3 normalMatrix(const Mat4& modelview) { return glm::inverse(glm::transpose(Mat3(modelview))); }

// ---- GL track: GL lights in float whatever C++ does. Here every parameter,
// scalars too, goes through the pointer forms glLightfv/glMaterialfv, which GL
// accepts for every one of them.

void enableLighting(int light_count) {
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  for (GLenum light = GL_LIGHT0; light < GLenum(GL_LIGHT0 + light_count); ++light) glEnable(light);
}

void setLightModel(const LightModel& model) {
  const GLint flags[] = {model.local_viewer ? GL_TRUE : GL_FALSE, model.two_side ? GL_TRUE : GL_FALSE};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient.r);
  glLightModeliv(GL_LIGHT_MODEL_LOCAL_VIEWER, &flags[0]);
  glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, &flags[1]);
}

void setLight(int index, const Light& light) {
  const GLenum id = GL_LIGHT0 + index;
  glLightfv(id, GL_POSITION, &light.position.x);
  glLightfv(id, GL_AMBIENT, &light.ambient.r);
  glLightfv(id, GL_DIFFUSE, &light.diffuse.r);
  glLightfv(id, GL_SPECULAR, &light.specular.r);
  glLightfv(id, GL_SPOT_DIRECTION, &light.spot_direction.x);
  glLightfv(id, GL_SPOT_EXPONENT, &light.spot_exponent);
  glLightfv(id, GL_SPOT_CUTOFF, &light.spot_cutoff);
  glLightfv(id, GL_CONSTANT_ATTENUATION, &light.constant_attenuation);
  glLightfv(id, GL_LINEAR_ATTENUATION, &light.linear_attenuation);
  glLightfv(id, GL_QUADRATIC_ATTENUATION, &light.quadratic_attenuation);
}

void setMaterial(const Material& m) {
  for (const auto& [name, values] : {std::pair{GL_AMBIENT, &m.ambient.r}, std::pair{GL_DIFFUSE, &m.diffuse.r},
                                     std::pair{GL_SPECULAR, &m.specular.r}, std::pair{GL_EMISSION, &m.emission.r},
                                     std::pair{GL_SHININESS, &m.shininess}})
    glMaterialfv(GL_FRONT_AND_BACK, name, values);
}

void drawLitMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    const Vec3& n = mesh.normals[i];
    glNormal3f(n.x, n.y, n.z);
    glVertex3fv(&mesh.positions[i].x);
  }
  glEnd();
}

// Colour material through pointers to the tracked fields.
Material colorMaterial(const Material& m, const Color4& c, ColorMaterialMode mode) {
  Material out = m;
  Color4* first = nullptr;
  Color4* second = nullptr;
  switch (mode) {
    case ColorMaterialMode::None: break;
    case ColorMaterialMode::Ambient: first = &out.ambient; break;
    case ColorMaterialMode::Diffuse: first = &out.diffuse; break;
    case ColorMaterialMode::Specular: first = &out.specular; break;
    case ColorMaterialMode::Emission: first = &out.emission; break;
    case ColorMaterialMode::AmbientAndDiffuse: first = &out.diffuse, second = &out.ambient; break;
  }
  for (Color4* field : {first, second})
    if (field) *field = c;
  return out;
}

void setColorMaterial(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::None: glDisable(GL_COLOR_MATERIAL); return;
    case ColorMaterialMode::Ambient: glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT); break;
    case ColorMaterialMode::Diffuse: glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE); break;
    case ColorMaterialMode::Specular: glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR); break;
    case ColorMaterialMode::Emission: glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION); break;
    case ColorMaterialMode::AmbientAndDiffuse: glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); break;
  }
  glEnable(GL_COLOR_MATERIAL);
}

// EX2.18, the targets' proportions with colours picked by eye from the
// targets (what a student matching the pictures would write).
Material lookMaterial(MaterialLook look) {
  const auto metal = [](Color4 c, float shininess) {
    return Material{{0.1f * c.r, 0.1f * c.g, 0.1f * c.b, 1}, {0.3f * c.r, 0.3f * c.g, 0.3f * c.b, 1},
                    {0.55f * c.r, 0.55f * c.g, 0.55f * c.b, 1}, {0, 0, 0, 1}, shininess};
  };
  const auto plastic = [](Color4 c, float shininess) {
    return Material{{0.1f * c.r, 0.1f * c.g, 0.1f * c.b, 1}, {0.55f * c.r, 0.55f * c.g, 0.55f * c.b, 1},
                    {0.3f, 0.3f, 0.3f, 1}, {0, 0, 0, 1}, shininess};
  };
  switch (look) {
    case MaterialLook::Gold: return metal({0.98f, 0.74f, 0.3f, 1}, 45);
    case MaterialLook::Silver: return metal({0.93f, 0.93f, 0.93f, 1}, 75);
    case MaterialLook::RedPlastic: return plastic({0.88f, 0.06f, 0.06f, 1}, 32);
    case MaterialLook::WhitePlastic: return plastic({0.93f, 0.93f, 0.93f, 1}, 28);
    case MaterialLook::Clay: return {{0.07f, 0.04f, 0.028f, 1}, {0.62f, 0.37f, 0.24f, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, 0};
  }
  return {};
}

}  // namespace shadelab::ex02

// A correct exercise 02 computed in double precision (a legitimate variant,
// tests/e2e/variants_test.cpp): every math-track function converts its float
// arguments to glm::dvec3 / glm::dmat3, works in double and rounds to float
// only when it returns. The contracts are exact formulas; double is closer to
// them than float, so it must score full marks on every scene. The spot cone's
// cosine is sin(90 - cutoff) in degrees, exact at cutoffs 0 and 90, where
// cos(radians(90)) in double is 6e-17, not the contract's 0. The GL track sets
// its parameters from tables and passes vectors with glNormal3fv/glVertex3fv.
#include "shadelab/api/ex02_lighting.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace shadelab::ex02 {

// Each file stands alone (it compiles when submitted as is): its helpers live
// here, not in a shared header.
namespace {

using DVec3 = glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

DVec3 widen(const Vec3& v) { return DVec3(v); }
DVec3 rgb(const Color4& c) { return DVec3(c.r, c.g, c.b); }

// Unit vector along v; the zero vector stays zero.
DVec3 unitOrZero(const DVec3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0.0 ? v / length : DVec3(0.0);
}

// x^s for x >= 0; shininess 0 means 1 (pow(0, 0) = 1).
double raise(double x, double s) { return s == 0.0 ? 1.0 : std::pow(x, s); }

DVec3 reflectD(const DVec3& l, const DVec3& n) { return 2.0 * glm::dot(n, l) * n - l; }

// Both speculars: 0 unless n.l > 0 (NaN included).
double phongD(const DVec3& n, const DVec3& l, const DVec3& v, double shininess) {
  if (!(glm::dot(n, l) > 0.0)) return 0.0;
  return raise(std::max(glm::dot(reflectD(l, n), v), 0.0), shininess);
}

double blinnD(const DVec3& n, const DVec3& l, const DVec3& v, double shininess) {
  if (!(glm::dot(n, l) > 0.0)) return 0.0;
  const DVec3 h = unitOrZero(l + v);
  return raise(std::max(glm::dot(n, h), 0.0), shininess);
}

double attenuationD(double d, double k0, double k1, double k2) { return 1.0 / (k0 + k1 * d + k2 * d * d); }

double spotD(const DVec3& light_to_point, const DVec3& axis, double exponent, double cutoff_degrees) {
  if (cutoff_degrees == 180.0) return 1.0;
  const double c = glm::dot(light_to_point, unitOrZero(axis));
  const double cos_cutoff = std::sin((90.0 - cutoff_degrees) * (kPi / 180.0));
  if (!(c >= cos_cutoff)) return 0.0;
  return raise(std::max(c, 0.0), exponent);
}

}  // namespace

Vec3 reflect(const Vec3& l, const Vec3& n) { return Vec3(reflectD(widen(l), widen(n))); }

float lambert(const Vec3& n, const Vec3& l) {
  return static_cast<float>(std::max(glm::dot(widen(n), widen(l)), 0.0));
}

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  return static_cast<float>(phongD(widen(n), widen(l), widen(v), shininess));
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  return static_cast<float>(blinnD(widen(n), widen(l), widen(v), shininess));
}

float distanceAttenuation(float d, float k0, float k1, float k2) {
  return static_cast<float>(attenuationD(d, k0, k1, k2));
}

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent, float cutoff_degrees) {
  return static_cast<float>(spotD(widen(light_to_point), widen(spot_direction), exponent, cutoff_degrees));
}

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  const DVec3 position = widen(point.position);
  DVec3 n = unitOrZero(widen(point.normal));
  if (model.two_side && !point.front_facing) n = -n;
  const DVec3 v = model.local_viewer ? unitOrZero(-position) : DVec3(0, 0, 1);
  DVec3 c = rgb(m.emission) + rgb(m.ambient) * rgb(model.ambient);
  for (const Light& light : lights) {
    DVec3 l;
    double factor = 1.0;  // attenuation x spot
    if (light.position.w == 0.0f) {
      l = unitOrZero(DVec3(light.position.x, light.position.y, light.position.z));
    } else {
      const DVec3 to_light =
          DVec3(light.position.x, light.position.y, light.position.z) / double(light.position.w) - position;
      l = unitOrZero(to_light);
      factor = attenuationD(std::sqrt(glm::dot(to_light, to_light)), light.constant_attenuation,
                            light.linear_attenuation, light.quadratic_attenuation) *
               spotD(-l, widen(light.spot_direction), light.spot_exponent, light.spot_cutoff);
    }
    const double diffuse = std::max(glm::dot(n, l), 0.0);
    const double spec = specular == SpecularModel::Blinn ? blinnD(n, l, v, m.shininess) : phongD(n, l, v, m.shininess);
    c += factor * (rgb(m.ambient) * rgb(light.ambient) + diffuse * rgb(m.diffuse) * rgb(light.diffuse) +
                   spec * rgb(m.specular) * rgb(light.specular));
  }
  c = glm::clamp(c, DVec3(0.0), DVec3(1.0));
  return {Vec3(c), std::clamp(m.diffuse.a, 0.0f, 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  return Vec3(unitOrZero(glm::cross(widen(p1) - widen(p0), widen(p2) - widen(p0))));
}

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  std::vector<DVec3> sums(mesh.positions.size(), DVec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const DVec3 p0 = widen(mesh.positions[i0]);
    const DVec3 area_weighted = glm::cross(widen(mesh.positions[i1]) - p0, widen(mesh.positions[i2]) - p0);
    for (auto i : {i0, i1, i2}) sums[i] += area_weighted;
  }
  std::vector<Vec3> normals;
  normals.reserve(sums.size());
  for (const DVec3& sum : sums) normals.emplace_back(unitOrZero(sum));
  return normals;
}

Mat3 normalMatrix(const Mat4& modelview) { return Mat3(glm::transpose(glm::inverse(glm::dmat3(Mat3(modelview))))); }

// ---- GL track: GL lights in float whatever C++ does. Here the parameters go
// through tables and the vectors through the glXxx3fv forms.

void enableLighting(int light_count) {
  for (GLenum capability : {GLenum(GL_LIGHTING), GLenum(GL_NORMALIZE)}) glEnable(capability);
  for (int i = 0; i < light_count; ++i) glEnable(GL_LIGHT0 + i);
}

void setLightModel(const LightModel& model) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient[0]);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side);
}

void setLight(int index, const Light& light) {
  const GLenum id = GL_LIGHT0 + index;
  const std::pair<GLenum, const float*> vectors[] = {
      {GL_POSITION, &light.position[0]}, {GL_AMBIENT, &light.ambient[0]},
      {GL_DIFFUSE, &light.diffuse[0]},   {GL_SPECULAR, &light.specular[0]},
      {GL_SPOT_DIRECTION, &light.spot_direction[0]}};
  for (const auto& [name, values] : vectors) glLightfv(id, name, values);
  const std::pair<GLenum, float> scalars[] = {{GL_SPOT_EXPONENT, light.spot_exponent},
                                              {GL_SPOT_CUTOFF, light.spot_cutoff},
                                              {GL_CONSTANT_ATTENUATION, light.constant_attenuation},
                                              {GL_LINEAR_ATTENUATION, light.linear_attenuation},
                                              {GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation}};
  for (const auto& [name, value] : scalars) glLightf(id, name, value);
}

void setMaterial(const Material& m) {
  const std::pair<GLenum, const float*> colors[] = {{GL_AMBIENT, &m.ambient[0]},
                                                    {GL_DIFFUSE, &m.diffuse[0]},
                                                    {GL_SPECULAR, &m.specular[0]},
                                                    {GL_EMISSION, &m.emission[0]}};
  for (const auto& [name, values] : colors) glMaterialfv(GL_FRONT_AND_BACK, name, values);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

void drawLitMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    glNormal3fv(&mesh.normals[i][0]);
    glVertex3fv(&mesh.positions[i][0]);
  }
  glEnd();
}

// Colour material: a copy, the same in any precision; the GL mode from a table.
Material colorMaterial(const Material& m, const Color4& c, ColorMaterialMode mode) {
  Material out = m;
  if (mode == ColorMaterialMode::Ambient || mode == ColorMaterialMode::AmbientAndDiffuse) out.ambient = c;
  if (mode == ColorMaterialMode::Diffuse || mode == ColorMaterialMode::AmbientAndDiffuse) out.diffuse = c;
  if (mode == ColorMaterialMode::Specular) out.specular = c;
  if (mode == ColorMaterialMode::Emission) out.emission = c;
  return out;
}

void setColorMaterial(ColorMaterialMode mode) {
  constexpr std::pair<ColorMaterialMode, GLenum> kModes[] = {{ColorMaterialMode::Ambient, GL_AMBIENT},
                                                             {ColorMaterialMode::Diffuse, GL_DIFFUSE},
                                                             {ColorMaterialMode::Specular, GL_SPECULAR},
                                                             {ColorMaterialMode::Emission, GL_EMISSION},
                                                             {ColorMaterialMode::AmbientAndDiffuse, GL_AMBIENT_AND_DIFFUSE}};
  glDisable(GL_COLOR_MATERIAL);
  for (const auto& [m, parameter] : kModes)
    if (m == mode) {
      glColorMaterial(GL_FRONT_AND_BACK, parameter);
      glEnable(GL_COLOR_MATERIAL);
    }
}

// EX2.18, a second good answer to the materials practical, written as
// literal coefficients (a lighter gold, a broader highlight).
Material lookMaterial(MaterialLook look) {
  switch (look) {
    case MaterialLook::Gold:
      return {{0.095f, 0.072f, 0.03f, 1}, {0.33f, 0.25f, 0.1f, 1}, {0.5f, 0.38f, 0.16f, 1}, {0, 0, 0, 1}, 40};
    case MaterialLook::Silver:
      return {{0.1f, 0.1f, 0.1f, 1}, {0.32f, 0.32f, 0.33f, 1}, {0.52f, 0.52f, 0.54f, 1}, {0, 0, 0, 1}, 60};
    case MaterialLook::RedPlastic:
      return {{0.08f, 0.005f, 0.005f, 1}, {0.48f, 0.03f, 0.03f, 1}, {0.36f, 0.36f, 0.36f, 1}, {0, 0, 0, 1}, 40};
    case MaterialLook::WhitePlastic:
      return {{0.09f, 0.09f, 0.09f, 1}, {0.55f, 0.55f, 0.53f, 1}, {0.3f, 0.3f, 0.3f, 1}, {0, 0, 0, 1}, 24};
    case MaterialLook::Clay:
      return {{0.084f, 0.048f, 0.031f, 1}, {0.6f, 0.34f, 0.22f, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, 0};
  }
  return {};
}

}  // namespace shadelab::ex02

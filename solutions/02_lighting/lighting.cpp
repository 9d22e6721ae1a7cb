// Exercise 02 - Lighting: reference solution (instructors only).
#include "shadelab/api/ex02_lighting.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <string_view>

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

// Known student mistakes (docs/mistakes.md): solutions/CMakeLists.txt builds
// one module per name in solutions/mistakes.json with SHADELAB_MISTAKE="Name".
// In the normal build no name matches and every mistake("...") compiles away.
#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE ""
#endif
constexpr bool mistake(std::string_view name) { return name == SHADELAB_MISTAKE; }

}  // namespace

namespace {
constexpr float kPi = 3.14159265358979323846f;

// normalize() that leaves a zero vector at zero instead of making NaNs.
Vec3 safeNormalize(const Vec3& v) {
  const float length2 = glm::dot(v, v);
  return length2 > 0.0f ? v / std::sqrt(length2) : Vec3(0.0f);
}

// x^s for x >= 0, with 0^0 = 1 (GL's limit for shininess 0).
float power(float x, float s) { return s == 0.0f ? 1.0f : std::pow(x, s); }

}  // namespace

Vec3 reflect(const Vec3& l, const Vec3& n) {
  if (mistake("ReflectSignFlipped")) return l - 2.0f * glm::dot(n, l) * n;
  if (mistake("ReflectWithoutFactorTwo")) return -l + glm::dot(n, l) * n;  // the projection counted once
  return -l + 2.0f * glm::dot(n, l) * n;
}

float lambert(const Vec3& n, const Vec3& l) {
  if (mistake("LambertNotClamped")) return glm::dot(n, l);  // a negative diffuse darkens the ambient
  if (mistake("LambertAbsoluteValue")) return std::abs(glm::dot(n, l));  // the far side lit as the near one
  return std::max(glm::dot(n, l), 0.0f);
}

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f) && !mistake("NoNlGate")) return 0.0f;
  return power(std::max(glm::dot(reflect(l, n), v), 0.0f), shininess);
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  if (!(glm::dot(n, l) > 0.0f) && !mistake("NoNlGate")) return 0.0f;
  const Vec3 h = mistake("UnnormalizedHalfVector") ? l + v
                 : mistake("BlinnUsesLightNotHalf") ? l  // (n.l)^s: the light vector for the half vector
                                                    : safeNormalize(l + v);
  return power(std::max(glm::dot(n, h), 0.0f), shininess);
}

float distanceAttenuation(float d, float k0, float k1, float k2) {
  if (mistake("QuadraticAttenuationNotSquared")) return 1.0f / (k0 + k1 * d + k2 * d);
  if (mistake("AttenuationNotInverted")) return k0 + k1 * d + k2 * d * d;  // the denominator alone
  return 1.0f / (k0 + k1 * d + k2 * d * d);
}

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent, float cutoff_degrees) {
  if (cutoff_degrees == 180.0f) return 1.0f;
  const float c = glm::dot(light_to_point, safeNormalize(spot_direction));
  const float cutoff_radians =
      mistake("SpotCutoffDegreesAsRadians") ? cutoff_degrees : cutoff_degrees * kPi / 180.0f;
  if (!(c >= std::cos(cutoff_radians)) != mistake("SpotConeInverted")) return 0.0f;  // lit outside the cone
  if (mistake("SpotExponentIgnored")) return 1.0f;  // a hard-edged cone, no falloff
  return power(std::max(c, 0.0f), exponent);
}

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  Vec3 n = safeNormalize(point.normal);
  if (model.two_side && !point.front_facing) n = -n;
  const Vec3 v = model.local_viewer ? safeNormalize(-point.position) : Vec3(0, 0, 1);
  const Vec3 scene_color = Vec3(m.emission) + Vec3(m.ambient) * Vec3(model.ambient);
  Vec3 c = scene_color;
  // c = (m_e + m_a s_a + sum ...) f(d): the scene color inside the first light's attenuation x spot
  if (mistake("AttenuationOnEmission") && !lights.empty()) c = Vec3(0.0f);
  for (const Light& light : lights) {
    Vec3 l;
    float factor = 1.0f;  // attenuation x spot
    if (light.position.w == 0.0f) {
      l = safeNormalize(Vec3(light.position));
    } else {
      const Vec3 to_light = mistake("LightVectorReversed") ? point.position - Vec3(light.position) / light.position.w
                                                           : Vec3(light.position) / light.position.w - point.position;
      const float d = std::sqrt(glm::dot(to_light, to_light));
      l = safeNormalize(to_light);
      factor = distanceAttenuation(d, light.constant_attenuation, light.linear_attenuation,
                                   light.quadratic_attenuation) *
               spotlightFactor(-l, light.spot_direction, light.spot_exponent, light.spot_cutoff);
    }
    const float diffuse = lambert(n, l);
    const bool blinn = (specular == SpecularModel::Blinn) != mistake("PhongBlinnSwapped");
    const float spec = mistake("SpecularMissing") ? 0.0f
                       : blinn                     ? blinnSpecular(n, l, v, m.shininess)
                                                   : phongSpecular(n, l, v, m.shininess);
    Vec3 terms = (mistake("LightAmbientMissing") ? Vec3(0.0f) : Vec3(m.ambient) * Vec3(light.ambient)) +
                 diffuse * Vec3(m.diffuse) * Vec3(light.diffuse) +
                 spec * Vec3(m.specular) * Vec3(light.specular);
    if (mistake("AttenuationOnEmission") && &light == &lights.front()) terms += scene_color;
    c += factor * terms;
  }
  c = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
  return {c, std::clamp(m.diffuse.a, 0.0f, 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  if (mistake("FaceNormalReversed")) return safeNormalize(glm::cross(p2 - p0, p1 - p0));  // clockwise
  return safeNormalize(glm::cross(p1 - p0, p2 - p0));
}

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size(), Vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const Vec3 weighted = glm::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    if (mistake("SmoothNormalsOverwritten")) {  // = for +=: each vertex keeps the last face it is in
      sums[i0] = sums[i1] = sums[i2] = weighted;
      continue;
    }
    sums[i0] += weighted;
    sums[i1] += weighted;
    sums[i2] += weighted;
  }
  for (Vec3& n : sums) n = safeNormalize(n);
  return sums;
}

Mat3 normalMatrix(const Mat4& modelview) {
  if (mistake("NormalMatrixNotInverse")) return Mat3(modelview);
  if (mistake("NormalMatrixNotTransposed")) return glm::inverse(Mat3(modelview));
  return glm::transpose(glm::inverse(Mat3(modelview)));
}

Material colorMaterial(const Material& material, const Color4& color, ColorMaterialMode mode) {
  // glColor used under lighting although colour material is off:
  if (mistake("ColorMaterialNoneTracksDiffuse") && mode == ColorMaterialMode::None) mode = ColorMaterialMode::Diffuse;
  Material m = material;
  switch (mode) {
    case ColorMaterialMode::None: break;
    case ColorMaterialMode::Ambient: m.ambient = color; break;
    case ColorMaterialMode::Diffuse: m.diffuse = color; break;
    case ColorMaterialMode::Specular: m.specular = color; break;
    case ColorMaterialMode::Emission: m.emission = color; break;
    case ColorMaterialMode::AmbientAndDiffuse:
      if (!mistake("AmbientAndDiffuseSetsDiffuseOnly")) m.ambient = color;
      m.diffuse = color;
      break;
  }
  return m;
}

void enableLighting(int light_count) {
  if (!mistake("LightingNotEnabled")) glEnable(GL_LIGHTING);  // without it GL draws the current colour
  for (int i = 0; i < light_count; ++i) glEnable(GL_LIGHT0 + i);
  if (!mistake("NormalizeNotEnabled")) glEnable(GL_NORMALIZE);
}

void setLightModel(const LightModel& model) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient[0]);
  if (!mistake("LocalViewerNotSet")) glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  if (!mistake("TwoSideIgnored")) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
}

void setLight(int index, const Light& light) {
  const GLenum id = GL_LIGHT0 + index;
  // A w of 1 makes a directional light a point light at its direction.
  const Vec4 position = mistake("LightPositionWAlwaysOne") ? Vec4(Vec3(light.position), 1.0f) : light.position;
  glLightfv(id, GL_POSITION, &position[0]);
  glLightfv(id, GL_AMBIENT, &light.ambient[0]);
  glLightfv(id, GL_DIFFUSE, &light.diffuse[0]);
  glLightfv(id, GL_SPECULAR, &light.specular[0]);
  glLightfv(id, GL_SPOT_DIRECTION, &light.spot_direction[0]);
  glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
  if (!mistake("SpotCutoffNotSet")) glLightf(id, GL_SPOT_CUTOFF, light.spot_cutoff);  // GL's default 180: no cone
  glLightf(id, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
  glLightf(id, GL_LINEAR_ATTENUATION, light.linear_attenuation);
  glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
}

void setMaterial(const Material& m) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse[0]);
  if (!mistake("SpecularMaterialNotSet")) glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission[0]);
  if (!mistake("ShininessNotSet")) glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

void drawLitMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    const Vec3& n = mesh.normals[i];
    const bool late = mistake("NormalAfterVertex");  // each vertex then takes the previous vertex's normal
    // Without any glNormal every vertex is lit with GL's default normal (0, 0, 1):
    if (!late && !mistake("LitMeshNormalNotSet")) glNormal3f(n.x, n.y, n.z);
    const Vec3& p = mesh.positions[i];
    glVertex3f(p.x, p.y, p.z);
    if (late) glNormal3f(n.x, n.y, n.z);
  }
  glEnd();
}

namespace {
GLenum colorMaterialParameter(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::Ambient: return GL_AMBIENT;
    case ColorMaterialMode::Diffuse: return GL_DIFFUSE;
    case ColorMaterialMode::Specular: return GL_SPECULAR;
    case ColorMaterialMode::Emission: return GL_EMISSION;
    default: return GL_AMBIENT_AND_DIFFUSE;
  }
}
}  // namespace

void setColorMaterial(ColorMaterialMode mode) {
  if (mode == ColorMaterialMode::None) {
    // Left on, the next object's glColor goes on replacing its material:
    if (!mistake("ColorMaterialNeverDisabled")) glDisable(GL_COLOR_MATERIAL);
    return;
  }
  // Without it GL tracks its default, ambient and diffuse, whatever the mode:
  if (!mistake("ColorMaterialModeNotSet")) glColorMaterial(GL_FRONT_AND_BACK, colorMaterialParameter(mode));
  glEnable(GL_COLOR_MATERIAL);
}

// The targets of the materials practical (TP3). They follow the lecture's
// table and advice: m_a about 0.1 of the colour, m_a + m_d + m_s < 1; a metal's
// m_s is large and has its colour, a plastic's is grey, clay has none.
Material lookMaterial(MaterialLook look) {
  const auto rgb = [](float r, float g, float b, float k) { return Color4{k * r, k * g, k * b, 1}; };
  const auto metal = [&](float r, float g, float b, float shininess) {
    return Material{rgb(r, g, b, 0.1f), rgb(r, g, b, 0.3f), rgb(r, g, b, 0.55f), {0, 0, 0, 1}, shininess};
  };
  const auto plastic = [&](float r, float g, float b, float shininess) {
    return Material{rgb(r, g, b, 0.1f), rgb(r, g, b, 0.55f), rgb(1, 1, 1, 0.3f), {0, 0, 0, 1}, shininess};
  };
  switch (look) {
    case MaterialLook::Gold: return metal(1.0f, 0.76f, 0.33f, 50);
    case MaterialLook::Silver: return metal(0.95f, 0.95f, 0.97f, 70);
    case MaterialLook::RedPlastic: return plastic(0.9f, 0.08f, 0.06f, 30);
    case MaterialLook::WhitePlastic: return plastic(0.95f, 0.95f, 0.93f, 30);
    case MaterialLook::Clay: return {rgb(0.72f, 0.42f, 0.28f, 0.1f), rgb(0.72f, 0.42f, 0.28f, 0.85f), {0, 0, 0, 1},
                                     {0, 0, 0, 1}, 0};
  }
  return {};
}

}  // namespace shadelab::ex02

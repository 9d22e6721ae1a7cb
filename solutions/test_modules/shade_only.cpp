// Exercise 02 with only shade() (EX2.7) written: every other function is the
// stub. A scene whose purpose is shade() must grade with this alone
// (tests/e2e/needs_test.cpp): the framework supplies what a scene does not
// test, such as the normal matrix of a rigid modelview. The helpers are
// shade()'s own, as a student who wrote only shade() would have them.
//
// Built a second time with SHADELAB_SPECULAR_OVERFLOWS as the module
// specular_overflow, a test fixture: h = l + v unnormalised and the exponent
// 8 times the shininess, so that (n.h)^(8 s) is Inf wherever n.h > 2^(128 / 8 s),
// on every highlight (the term breakdown must keep that to the specular term).
#include "shadelab/api/ex02_lighting.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace shadelab::ex02 {

Vec3 reflect(const Vec3& l, const Vec3& n) {
  // TODO(EX2.1): r = -l + 2 (n.l) n.
  (void)l;
  (void)n;
  throw NotImplemented("EX2.1 reflect");
}

float lambert(const Vec3& n, const Vec3& l) {
  // TODO(EX2.2): max(n.l, 0).
  (void)n;
  (void)l;
  throw NotImplemented("EX2.2 lambert");
}

float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  // TODO(EX2.3): 0 if n.l <= 0, else max(r.v, 0)^shininess (pow(0,0) = 1).
  (void)n;
  (void)l;
  (void)v;
  (void)shininess;
  throw NotImplemented("EX2.3 phongSpecular");
}

float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess) {
  // TODO(EX2.4): 0 if n.l <= 0, else max(n.h, 0)^shininess, h = normalize(l + v).
  (void)n;
  (void)l;
  (void)v;
  (void)shininess;
  throw NotImplemented("EX2.4 blinnSpecular");
}

float distanceAttenuation(float d, float k0, float k1, float k2) {
  // TODO(EX2.5): 1 / (k0 + k1 d + k2 d^2).
  (void)d;
  (void)k0;
  (void)k1;
  (void)k2;
  throw NotImplemented("EX2.5 distanceAttenuation");
}

float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent,
                      float cutoff_degrees) {
  // TODO(EX2.6): 1 for cutoff 180; c^exponent inside the cone, 0 outside.
  (void)light_to_point;
  (void)spot_direction;
  (void)exponent;
  (void)cutoff_degrees;
  throw NotImplemented("EX2.6 spotlightFactor");
}

namespace {

Vec3 unit(const Vec3& v) {
  const float length2 = glm::dot(v, v);
  return length2 > 0.0f ? v / std::sqrt(length2) : Vec3(0.0f);
}

float power(float x, float s) { return s == 0.0f ? 1.0f : std::pow(x, s); }

}  // namespace

Color4 shade(const SurfacePoint& point, const Material& m, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  Vec3 n = unit(point.normal);
  if (model.two_side && !point.front_facing) n = -n;
  const Vec3 v = model.local_viewer ? unit(-point.position) : Vec3(0, 0, 1);
  Vec3 c = Vec3(m.emission) + Vec3(m.ambient) * Vec3(model.ambient);
  for (const Light& light : lights) {
    Vec3 l;
    float factor = 1.0f;
    if (light.position.w == 0.0f) {
      l = unit(Vec3(light.position));
    } else {
      const Vec3 to_light = Vec3(light.position) / light.position.w - point.position;
      const float d = std::sqrt(glm::dot(to_light, to_light));
      l = unit(to_light);
      float spot = 1.0f;
      if (light.spot_cutoff != 180.0f) {
        const float cosine = glm::dot(-l, unit(light.spot_direction));
        spot = !(cosine >= std::cos(light.spot_cutoff * 3.14159265358979323846f / 180.0f))
                   ? 0.0f
                   : power(std::max(cosine, 0.0f), light.spot_exponent);
      }
      factor = 1.0f / (light.constant_attenuation + light.linear_attenuation * d + light.quadratic_attenuation * d * d) *
               spot;
    }
    const float diffuse = std::max(glm::dot(n, l), 0.0f);
    float spec = 0.0f;
    if (glm::dot(n, l) > 0.0f) {
#ifdef SHADELAB_SPECULAR_OVERFLOWS
      const Vec3 h = l + v;
      const float shininess = 8.0f * m.shininess;
#else
      const Vec3 h = unit(l + v);
      const float shininess = m.shininess;
#endif
      spec = specular == SpecularModel::Blinn ? power(std::max(glm::dot(n, h), 0.0f), shininess)
                                              : power(std::max(glm::dot(-l + 2.0f * glm::dot(n, l) * n, v), 0.0f),
                                                      shininess);
    }
    c += factor * (Vec3(m.ambient) * Vec3(light.ambient) + diffuse * Vec3(m.diffuse) * Vec3(light.diffuse) +
                   spec * Vec3(m.specular) * Vec3(light.specular));
  }
  c = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
  return {c, std::clamp(m.diffuse.a, 0.0f, 1.0f)};
}

Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  // TODO(EX2.8): normalize((p1 - p0) x (p2 - p0)); (0,0,0) if degenerate.
  (void)p0;
  (void)p1;
  (void)p2;
  throw NotImplemented("EX2.8 faceNormal");
}

std::vector<Vec3> smoothNormals(const Mesh& mesh) {
  // TODO(EX2.9): per vertex, the normalized sum of its triangles' (p1-p0)x(p2-p0).
  (void)mesh;
  throw NotImplemented("EX2.9 smoothNormals");
}

Mat3 normalMatrix(const Mat4& modelview) {
  // TODO(EX2.10): the inverse transpose of the upper-left 3x3.
  (void)modelview;
  throw NotImplemented("EX2.10 normalMatrix");
}

Material colorMaterial(const Material& material, const Color4& color, ColorMaterialMode mode) {
  (void)material;
  (void)color;
  (void)mode;
  throw NotImplemented("EX2.16 colorMaterial");
}

void enableLighting(int light_count) {
  // TODO(EX2.11): glEnable(GL_LIGHTING), each GL_LIGHTi, GL_NORMALIZE.
  (void)light_count;
  throw NotImplemented("EX2.11 enableLighting");
}

void setLightModel(const LightModel& model) {
  // TODO(EX2.12): glLightModelfv / glLightModeli.
  (void)model;
  throw NotImplemented("EX2.12 setLightModel");
}

void setLight(int index, const Light& light) {
  // TODO(EX2.13): glLightfv / glLightf for GL_LIGHT0 + index.
  (void)index;
  (void)light;
  throw NotImplemented("EX2.13 setLight");
}

void setMaterial(const Material& material) {
  // TODO(EX2.14): glMaterialfv / glMaterialf on GL_FRONT_AND_BACK.
  (void)material;
  throw NotImplemented("EX2.14 setMaterial");
}

void drawLitMesh(const Mesh& mesh) {
  // TODO(EX2.15): glBegin; per index glNormal3f, glVertex3f; glEnd.
  (void)mesh;
  throw NotImplemented("EX2.15 drawLitMesh");
}

void setColorMaterial(ColorMaterialMode mode) {
  (void)mode;
  throw NotImplemented("EX2.17 setColorMaterial");
}

}  // namespace shadelab::ex02

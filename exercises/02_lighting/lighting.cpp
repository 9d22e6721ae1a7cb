// Exercise 02 - Lighting. Implement each function; the contracts are in
// framework/include/shadelab/api/ex02_lighting.h and the task in README.md.
// Each stub throws NotImplemented until you replace it.
#include "shadelab/api/ex02_lighting.h"

#include <GL/gl.h>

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

Color4 shade(const SurfacePoint& point, const Material& material, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular) {
  // TODO(EX2.7): emission + global ambient + the sum over the lights; clamp.
  (void)point;
  (void)material;
  (void)lights;
  (void)model;
  (void)specular;
  throw NotImplemented("EX2.7 shade");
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
  // TODO(EX2.16): replace the parameter(s) `mode` names by color; None changes nothing.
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
  // TODO(EX2.17): None: glDisable(GL_COLOR_MATERIAL); else glColorMaterial, then glEnable.
  (void)mode;
  throw NotImplemented("EX2.17 setColorMaterial");
}

Material lookMaterial(MaterialLook look) {
  // TODO(EX2.18): the lecture's TP3. For each look, replace its `break` with
  // `return m;` after setting m's ambient, diffuse, specular and shininess.
  // Look at the target first: build/shadelab render shows yours, the report
  // (and shadelab-view) show both.
  Material m;
  switch (look) {
    case MaterialLook::Gold: break;          // a metal: its highlight has its colour
    case MaterialLook::Silver: break;        // a metal
    case MaterialLook::RedPlastic: break;    // a plastic: its highlight has the light's colour
    case MaterialLook::WhitePlastic: break;  // a plastic
    case MaterialLook::Clay: break;          // no highlight at all
  }
  (void)m;
  throw NotImplemented("EX2.18 lookMaterial");
}

}  // namespace shadelab::ex02

// Exercise 02 - Lighting. The contract of every function you implement in
// exercises/02_lighting/lighting.cpp. Read exercises/02_lighting/README.md first.
//
// Conventions: all vectors are in eye space (the camera at the origin looking
// down -z). "Toward" vectors point away from the surface: l toward the light,
// v toward the viewer. Unless a contract says otherwise, direction arguments are
// unit length. Colors are linear RGB(A), nominally in [0,1].
#pragma once

#include "shadelab/api/lighting_types.h"
#include "shadelab/api/mesh.h"

#include <vector>

namespace shadelab::ex02 {

// ---- Math track -------------------------------------------------------------

// EX2.1  The lecture's reflection of the light vector about the normal:
//        r = -l + 2 (n.l) n.   n, l unit; returns a unit vector when they are.
Vec3 reflect(const Vec3& l, const Vec3& n);

// EX2.2  Lambert's diffuse factor max(n.l, 0).
float lambert(const Vec3& n, const Vec3& l);

// EX2.3  The lecture's Phong specular factor max(r.v, 0)^shininess with r = reflect(l, n),
//        and, as OpenGL does, 0 whenever n.l <= 0 (a light behind the surface
//        makes no highlight). shininess in [0,128]; pow(0, 0) counts as 1.
float phongSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess);

// EX2.4  OpenGL's (Blinn's) specular factor max(n.h, 0)^shininess with the half
//        vector h = normalize(l + v), and 0 whenever n.l <= 0. If l + v = 0, h
//        cannot be formed: take n.h = 0. shininess in [0,128]; pow(0, 0) counts as 1.
float blinnSpecular(const Vec3& n, const Vec3& l, const Vec3& v, float shininess);

// EX2.5  Distance attenuation f(d) = 1 / (k0 + k1 d + k2 d^2) of a positional light
//        at distance d >= 0 (eye-space units), k0, k1, k2 >= 0, not all zero.
float distanceAttenuation(float d, float k0, float k1, float k2);

// EX2.6  The spotlight factor. light_to_point: unit vector from the light to the
//        surface point; spot_direction: the spot's axis (any length > 0);
//        exponent in [0,128]; cutoff_degrees in [0,90], or 180 for "not a spot".
//        180 -> 1. Otherwise, with c = light_to_point . normalize(spot_direction):
//        c >= cos(cutoff) -> c^exponent (the GL 2.1 rule), else 0.
float spotlightFactor(const Vec3& light_to_point, const Vec3& spot_direction, float exponent,
                      float cutoff_degrees);

enum class SpecularModel { Blinn, Phong };

// A point on a surface, as the pipeline hands it to shade().
struct SurfacePoint {
  Vec3 position;             // eye space
  Vec3 normal;               // eye space, NOT necessarily unit length: normalize it
                             // (as GL_NORMALIZE does); a zero normal gives no
                             // diffuse and no specular light
  bool front_facing = true;  // whether the primitive faces the viewer
};

// EX2.7  The complete local lighting model (the lecture's, with OpenGL's rules):
//   c = emission + ambient_m * model.ambient
//       + sum over lights i of  att_i * spot_i * ( ambient_m * ambient_i
//                                                  + lambert * diffuse_m * diffuse_i
//                                                  + specular * specular_m * specular_i )
//   - lights[i].position is in eye space; w = 0: directional toward (x,y,z), and
//     att = spot = 1 (as Mesa does; a spot needs a position);
//     w != 0: positional at xyz/w, att = distanceAttenuation(d, k0, k1, k2) and
//     spot_i = spotlightFactor(-l, lights[i].spot_direction (eye space), ...).
//   - v = normalize(-position) with model.local_viewer, else (0, 0, 1).
//   - specular = blinnSpecular (OpenGL) or phongSpecular (the lecture), per `specular`.
//   - model.two_side and a back-facing point: light it with -normal.
//   - Each rgb component is clamped to [0,1]; alpha = material.diffuse alpha.
Color4 shade(const SurfacePoint& point, const Material& material, const std::vector<Light>& lights,
             const LightModel& model, SpecularModel specular);

// EX2.8  The unit normal of the counter-clockwise triangle (p0, p1, p2):
//        normalize((p1 - p0) x (p2 - p0)). A degenerate triangle gives (0, 0, 0).
Vec3 faceNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2);

// EX2.9  Smooth vertex normals for a triangle mesh (mesh.primitive == Triangles):
//        for each vertex, the normalized sum of the unnormalized face normals
//        (p1 - p0) x (p2 - p0) of the triangles that use it (area weighting).
//        Returns one normal per mesh.positions entry; unused vertices get (0, 0, 0).
std::vector<Vec3> smoothNormals(const Mesh& mesh);

// EX2.10 The normal matrix: the inverse transpose of the upper-left 3x3 of the
//        modelview, which keeps normals perpendicular under non-uniform scaling.
Mat3 normalMatrix(const Mat4& modelview);

// EX2.16 Colour material: the material a vertex of color c (its glColor) is lit
//        with. Each parameter `mode` names is replaced by c, all four components
//        (AmbientAndDiffuse: both ambient and diffuse); the other parameters and
//        the shininess are kept. None: GL_COLOR_MATERIAL is off, and under
//        lighting glColor is ignored: the material comes back unchanged.
Material colorMaterial(const Material& material, const Color4& color, ColorMaterialMode mode);

// EX2.18 The lecture's materials practical (TP3): the coefficients that give
//        `look` its appearance, chosen by you. Each look's scene lights your
//        material with OpenGL's own lighting (the framework's calls, not yours)
//        and compares it with a target rendered from coefficients you do not
//        see, by perceptual colour difference: any material that looks right
//        passes (docs/grading.md, "Looks"). Colours in [0, 1], alpha 1,
//        shininess in [0, 128]. The lecture's advice (m_a + m_d + m_s < 1,
//        m_a about 0.1, shininess in [0, 100]; a metal's highlight has its
//        colour, a plastic's the light's, clay has none) comes back as hints.
Material lookMaterial(MaterialLook look);

// ---- GL track: you write the OpenGL calls -------------------------------------
// The framework calls, in this order: enableLighting, setLightModel, setLight for
// each light (with the camera's view matrix on the modelview stack, so GL moves
// the light into eye space), then per object setMaterial and drawLitMesh (with
// that object's modelview loaded). In a scene with "color_material", per object
// setColorMaterial comes first, then setMaterial, and the framework draws the
// mesh itself with a glColor per vertex (drawLitMesh is not called).

// EX2.11 glEnable GL_LIGHTING, GL_LIGHT0 .. GL_LIGHT(light_count-1), and
//        GL_NORMALIZE (so scaled normals are renormalized).
void enableLighting(int light_count);

// EX2.12 glLightModelfv/glLightModeli: GL_LIGHT_MODEL_AMBIENT, _LOCAL_VIEWER, _TWO_SIDE.
void setLightModel(const LightModel& model);

// EX2.13 glLightfv/glLightf for GL_LIGHT0 + index: position (world space, as given),
//        ambient, diffuse, specular, spot direction, exponent and cutoff, and the
//        three attenuation coefficients.
void setLight(int index, const Light& light);

// EX2.14 glMaterialfv/glMaterialf for GL_FRONT_AND_BACK: ambient, diffuse,
//        specular, emission, shininess.
void setMaterial(const Material& material);

// EX2.15 Draw the mesh: one glBegin/glEnd in the mode of mesh.primitive; per index
//        glNormal3f(mesh.normals[i]) then glVertex3f(mesh.positions[i]).
void drawLitMesh(const Mesh& mesh);

// EX2.17 Colour material for GL_FRONT_AND_BACK. None: glDisable(GL_COLOR_MATERIAL),
//        so the next object is lit with its own material. Otherwise
//        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
//        GL_EMISSION or GL_AMBIENT_AND_DIFFUSE) first, then
//        glEnable(GL_COLOR_MATERIAL): enabling copies the current color into the
//        parameters of the mode then in force, and GL's default mode is
//        GL_AMBIENT_AND_DIFFUSE.
void setColorMaterial(ColorMaterialMode mode);

}  // namespace shadelab::ex02

// ---- The list of this exercise's functions (framework use) ------------------
// X(tag, name, track), one line per function above, as in ex01_color.h: a
// new function is its contract above plus its line here.
#define SHADELAB_EX02_FUNCTIONS(X)     \
  X(EX2_1, reflect, Math)              \
  X(EX2_2, lambert, Math)              \
  X(EX2_3, phongSpecular, Math)        \
  X(EX2_4, blinnSpecular, Math)        \
  X(EX2_5, distanceAttenuation, Math)  \
  X(EX2_6, spotlightFactor, Math)      \
  X(EX2_7, shade, Math)                \
  X(EX2_8, faceNormal, Math)           \
  X(EX2_9, smoothNormals, Math)        \
  X(EX2_10, normalMatrix, Math)        \
  X(EX2_11, enableLighting, Gl)        \
  X(EX2_12, setLightModel, Gl)         \
  X(EX2_13, setLight, Gl)              \
  X(EX2_14, setMaterial, Gl)           \
  X(EX2_15, drawLitMesh, Gl)          \
  X(EX2_16, colorMaterial, Math)       \
  X(EX2_17, setColorMaterial, Gl)       \
  X(EX2_18, lookMaterial, Math)

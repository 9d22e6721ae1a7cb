// EX2.7 shade: GL 2.1's per-vertex lighting model, term by term and on random scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

struct ShadeExpectation {
  double rgb[3];  // clamped
  double tol[3];
  double alpha;
};

// The contract's lighting model in double. Directional lights must have
// spot_cutoff 180: the contract does not say what light_to_point is for them.
ShadeExpectation expectedShade(const SurfacePoint& p, const Material& m, const std::vector<Light>& lights,
                               const LightModel& model, SpecularModel sm) {
  D3 n = normalizedOrZero(dbl(p.normal));
  if (model.two_side && !p.front_facing) n = -n;
  const D3 position = dbl(p.position);
  const D3 v = model.local_viewer ? normalizedOrZero(-position) : D3(0, 0, 1);
  double c[3], scale[3], extra[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = double(m.emission[k]) + double(m.ambient[k]) * model.ambient[k];
    scale[k] = std::fabs(m.emission[k]) + std::fabs(double(m.ambient[k]) * model.ambient[k]);
    extra[k] = 0;
  }
  for (const Light& light : lights) {
    D3 l;
    double att = 1;
    Spot spot{1, 0};
    if (light.position.w == 0) {
      l = normalizedOrZero(dbl(Vec3(light.position)));
    } else {
      const D3 to_light = dbl(Vec3(light.position)) / double(light.position.w) - position;
      l = normalizedOrZero(to_light);
      att = attenuationD(glm::length(to_light), light.constant_attenuation, light.linear_attenuation,
                         light.quadratic_attenuation);
      spot = spotD(-l, dbl(light.spot_direction), light.spot_exponent, light.spot_cutoff);
    }
    const double diffuse = std::max(glm::dot(n, l), 0.0);
    const SpecBase b = sm == SpecularModel::Blinn ? blinnBase(n, l, v) : phongBase(n, l, v);
    const double spec = specValue(b, m.shininess), spec_tol = specTolerance(b, m.shininess);
    for (int k = 0; k < 3; ++k) {
      const double amb = double(m.ambient[k]) * light.ambient[k];
      const double dif = diffuse * m.diffuse[k] * light.diffuse[k];
      const double spe = spec * m.specular[k] * light.specular[k];
      const double bracket = std::fabs(amb) + std::fabs(dif) + std::fabs(spe);
      c[k] += att * spot.value * (amb + dif + spe);
      scale[k] += att * spot.value * bracket;
      extra[k] += att * (spot.value * (kBaseError * std::fabs(double(m.diffuse[k]) * light.diffuse[k]) +
                                       spec_tol * std::fabs(double(m.specular[k]) * light.specular[k])) +
                         spot.tol * bracket);
    }
  }
  ShadeExpectation e{};
  for (int k = 0; k < 3; ++k) {
    e.rgb[k] = std::clamp(c[k], 0.0, 1.0);
    e.tol[k] = 1e-6 + kRel * scale[k] + extra[k];
  }
  e.alpha = m.diffuse.a;
  return e;
}

std::string shadeCall(const SurfacePoint& p, const Material& m, const std::vector<Light>& lights,
                      const LightModel& model, SpecularModel sm) {
  std::string s = "shade(" + str(p) + ", " + str(m) + ", lights [";
  for (std::size_t i = 0; i < lights.size(); ++i) s += (i ? ", " : "") + str(lights[i]);
  return s + "], " + str(model) + ", " + str(sm) + ")";
}

// Returns whether every channel matched.
bool expectShade(const Ex02Table& ex02, const SurfacePoint& p, const Material& m,
                 const std::vector<Light>& lights, const LightModel& model, SpecularModel sm,
                 const std::string& why) {
  const ShadeExpectation e = expectedShade(p, m, lights, model, sm);
  const Color4 got = ex02.shade(p, m, lights, model, sm);
  bool ok = true;
  static const char* channel = "rgb";
  for (int k = 0; k < 3; ++k) {
    const bool channel_ok = std::fabs(got[k] - e.rgb[k]) <= e.tol[k];
    ok = ok && channel_ok;
    EXPECT_TRUE(channel_ok) << shadeCall(p, m, lights, model, sm) << "." << channel[k] << " returned "
                            << str(got[k]) << ", expected " << str(e.rgb[k]) << " (within " << str(e.tol[k])
                            << "); whole result " << str(got) << " [" << why << "]";
  }
  const bool alpha_ok = got.a == static_cast<float>(e.alpha);
  ok = ok && alpha_ok;
  EXPECT_TRUE(alpha_ok) << shadeCall(p, m, lights, model, sm) << ".a returned " << str(got.a) << ", expected "
                        << str(e.alpha) << " (the material's diffuse alpha) [" << why << "]";
  return ok;
}

// The same, for rgb values this test states by hand.
void expectShadeIs(const Ex02Table& ex02, const SurfacePoint& p, const Material& m,
                   const std::vector<Light>& lights, const LightModel& model, SpecularModel sm, const D3& rgb,
                   const std::string& why) {
  const ShadeExpectation e = expectedShade(p, m, lights, model, sm);
  for (int k = 0; k < 3; ++k)
    ASSERT_NEAR(e.rgb[k], rgb[k], 1e-6) << "test error, channel " << k << ": " << why;
  expectShade(ex02, p, m, lights, model, sm, why);
}

// Building blocks: everything black unless set.
Material blackMaterial() {
  Material m;
  m.ambient = m.diffuse = m.specular = m.emission = {0, 0, 0, 1};
  m.shininess = 0;
  return m;
}
LightModel darkModel() {
  LightModel model;
  model.ambient = {0, 0, 0, 1};
  return model;
}
Light directional(const Vec3& toward) {
  Light l;
  l.position = Vec4(toward, 0);
  return l;
}
Light positional(const Vec3& at) {
  Light l;
  l.position = Vec4(at, 1);
  return l;
}
Color4 grey(float g, float a = 1) { return {g, g, g, a}; }

const SurfacePoint kOrigin{{0, 0, 0}, {0, 0, 1}, true};
constexpr SpecularModel kBlinn = SpecularModel::Blinn, kPhong = SpecularModel::Phong;

EX02_TEST(EX2_7_shade, EmissionAndGlobalAmbientWithoutLights) {
  Material m = blackMaterial();
  m.emission = {0.1f, 0.2f, 0.3f, 1};
  m.ambient = {0.5f, 0.25f, 1, 1};
  m.diffuse = {0.9f, 0.9f, 0.9f, 0.7f};
  m.specular = grey(1);
  LightModel model;
  model.ambient = {0.2f, 0.4f, 0.6f, 1};
  for (SpecularModel sm : {kBlinn, kPhong})
    expectShadeIs(ex02, kOrigin, m, {}, model, sm, {0.2, 0.3, 0.9},
                  "no lights: emission + ambient_m * model ambient = (0.1 + 0.1, 0.2 + 0.1, 0.3 + 0.6)");
}

EX02_TEST(EX2_7_shade, EachTermAlone) {
  const LightModel model = darkModel();
  const Light white = [] {
    Light l = directional({0, 0.6f, 0.8f});
    l.ambient = l.diffuse = l.specular = {0.5f, 0.25f, 1, 1};
    return l;
  }();
  Material m = blackMaterial();
  m.emission = {0.3f, 0.2f, 0.1f, 1};
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.3, 0.2, 0.1}, "emission only");
  m = blackMaterial();
  m.ambient = grey(0.4f);
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.2, 0.1, 0.4},
                "ambient only: ambient_m * ambient_i");
  m = blackMaterial();
  m.diffuse = grey(0.5f);
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.2, 0.1, 0.4},
                "diffuse only: n.l = 0.8, 0.8 * diffuse_m * diffuse_i");
  m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 2;
  // h = normalize((0, 0.6, 1.8)): (n.h)^2 = 3.24 / 3.6 = 0.9.
  expectShadeIs(ex02, kOrigin, m, {white}, model, kBlinn, {0.45, 0.225, 0.9},
                "specular only (Blinn): (n.h)^2 = 0.9, times specular_m * specular_i");
}

EX02_TEST(EX2_7_shade, PhongOrBlinnAsAsked) {
  Material m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 10;
  Light light = directional({0.6f, 0, 0.8f});
  light.specular = grey(1);
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, D3(0.59049),
                "Blinn: (n.h)^10 = 0.9^5 = 0.59049");
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kPhong, D3(0.1073741824),
                "Phong: r = (-0.6, 0, 0.8), r.v = 0.8, 0.8^10 = 0.107");
}

EX02_TEST(EX2_7_shade, DirectionalLightIgnoresAttenuation) {
  Material m = blackMaterial();
  m.ambient = grey(0.5f);
  m.diffuse = {0.8f, 0.6f, 0.4f, 1};
  m.emission = {0.05f, 0.1f, 0.15f, 1};
  LightModel model;
  model.ambient = grey(0.2f);
  Light light = directional({0, 0, 2});  // not unit: normalized
  light.ambient = grey(0.8f);
  light.diffuse = grey(0.5f);
  light.constant_attenuation = 4;
  light.linear_attenuation = 3;
  light.quadratic_attenuation = 2;
  expectShadeIs(ex02, kOrigin, m, {light}, model, kBlinn, {0.95, 0.9, 0.85},
                "directional light (w = 0): attenuation 1 whatever k0, k1, k2");
}

EX02_TEST(EX2_7_shade, PositionalLightAttenuatesItsAmbientToo) {
  // d = 2, k = (1, 0, 1): att = 1/5. It scales the light's ambient and diffuse
  // terms, not the emission or the global ambient.
  Material m = blackMaterial();
  m.ambient = grey(0.5f);
  m.diffuse = {0.8f, 0.6f, 0.4f, 1};
  m.emission = {0.05f, 0.1f, 0.15f, 1};
  LightModel model;
  model.ambient = grey(0.2f);
  Light light = positional({0, 0, 2});
  light.ambient = grey(0.8f);
  light.diffuse = grey(0.5f);
  light.quadratic_attenuation = 1;
  expectShadeIs(ex02, kOrigin, m, {light}, model, kBlinn, {0.31, 0.34, 0.37},
                "emission + 0.1 + (0.4 ambient + diffuse) / 5");
  Light homogeneous = light;
  homogeneous.position = {0, 0, 4, 2};
  expectShadeIs(ex02, kOrigin, m, {homogeneous}, model, kBlinn, {0.31, 0.34, 0.37},
                "light position (0, 0, 4, 2) is the point (0, 0, 2)");
  const SurfacePoint away{{0, 0, 0}, {0, 0, -1}, true};
  expectShadeIs(ex02, away, m, {light}, model, kBlinn, {0.23, 0.28, 0.33},
                "normal away from the light: only the attenuated ambient 0.4 / 5 = 0.08 remains");
  Light direct = light;
  direct.quadratic_attenuation = 0;
  expectShadeIs(ex02, kOrigin, m, {direct}, model, kBlinn, {0.95, 0.9, 0.85},
                "k = (1, 0, 0): no attenuation");
}

EX02_TEST(EX2_7_shade, LightAtTheSurface) {
  // d = 0 with k0 = 2: att = 1/2, so the light's ambient term is 0.2 * 0.6 / 2 =
  // 0.06. The direction to the light is undefined there, so any diffuse or
  // specular in [0, 1] is accepted, but no NaN and nothing below the ambient part.
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = grey(0.5f);
  m.specular = grey(0.5f);
  m.shininess = 5;
  Light light = positional({1, 2, -3});
  light.ambient = grey(0.6f);
  light.diffuse = light.specular = grey(1);
  light.constant_attenuation = 2;
  light.quadratic_attenuation = 1;
  const SurfacePoint p{{1, 2, -3}, {0, 0, 1}, true};
  for (SpecularModel sm : {kBlinn, kPhong}) {
    const Color4 got = ex02.shade(p, m, {light}, darkModel(), sm);
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(got[k] >= 0.06f - 1e-6f && got[k] <= 1.0f)
          << shadeCall(p, m, {light}, darkModel(), sm) << " returned " << str(got)
          << ", expected each rgb component in [0.06, 1] (the attenuated ambient, no NaN) [light at the "
             "surface]";
  }
}

EX02_TEST(EX2_7_shade, SpotMultipliesEveryTermOfItsLight) {
  // Light at the origin pointing down -z; the point (3, 0, -4) is at distance 5,
  // light_to_point = (0.6, 0, -0.8), so c = 0.8 (36.9 degrees off the axis).
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = grey(0.5f);
  Light spot = positional({0, 0, 0});
  spot.ambient = grey(0.5f);
  spot.diffuse = grey(1);
  spot.spot_direction = {0, 0, -5};  // any length
  spot.spot_exponent = 2;
  const SurfacePoint p{{3, 0, -4}, {0, 0, 1}, true};  // n.l = 0.8
  spot.spot_cutoff = 45;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0.32),
                "inside cutoff 45: 0.8^2 (0.1 + 0.4) = 0.32");
  spot.spot_cutoff = 30;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0),
                "outside cutoff 30: 0, the light's ambient too");
  spot.spot_cutoff = 180;
  expectShadeIs(ex02, p, m, {spot}, darkModel(), kBlinn, D3(0.5), "cutoff 180: no spot");
}

EX02_TEST(EX2_7_shade, ClampsEachComponent) {
  Material m = blackMaterial();
  m.diffuse = grey(1);
  m.emission = {0, 0.5f, 0, 1};
  Light light = directional({0, 0, 1});
  light.diffuse = {100, -10, 0.25f, 1};
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, {1, 0, 0.25},
                "diffuse 100 clamps to 1; 0.5 - 10 clamps to 0; 0.25 stays");
  light.diffuse = grey(1e30f);
  expectShadeIs(ex02, kOrigin, m, {light}, darkModel(), kBlinn, {1, 1, 1}, "a 1e30 light clamps to 1");
}

EX02_TEST(EX2_7_shade, AlphaIsTheDiffuseAlpha) {
  Material m = blackMaterial();
  m.ambient = grey(0.5f, 0.5f);
  m.emission = grey(0.1f, 0.9f);
  m.specular = grey(0.5f, 0.3f);
  Light light = directional({0, 0, 1});
  light.ambient = grey(0.2f, 0.1f);
  light.diffuse = grey(0.2f, 0.6f);
  for (float alpha : {0.25f, 0.0f, 1.0f}) {
    m.diffuse = grey(0.5f, alpha);
    expectShade(ex02, kOrigin, m, {light}, LightModel{}, kBlinn, "alpha = diffuse alpha " + str(alpha));
    expectShade(ex02, kOrigin, m, {}, LightModel{}, kPhong, "no lights, alpha = diffuse alpha " + str(alpha));
  }
}

EX02_TEST(EX2_7_shade, ZeroNormalGivesOnlyAmbientAndEmission) {
  // Shininess 0 would make the specular 1 wherever lit: it must still be 0.
  Material m = blackMaterial();
  m.ambient = grey(0.2f);
  m.diffuse = m.specular = grey(1);
  m.emission = {0.1f, 0, 0, 1};
  LightModel model;
  model.ambient = grey(0.5f);
  Light sun = directional({0, 0, 1});
  sun.ambient = grey(0.25f);
  sun.diffuse = sun.specular = grey(1);
  Light lamp = positional({0, 0, 3});
  lamp.ambient = grey(1);
  lamp.diffuse = lamp.specular = grey(1);
  lamp.quadratic_attenuation = 1;  // att = 1 / 10
  const SurfacePoint zero{{0, 0, 0}, {0, 0, 0}, true};
  for (SpecularModel sm : {kBlinn, kPhong}) {
    expectShadeIs(ex02, zero, m, {sun, lamp}, model, sm, {0.27, 0.17, 0.17},
                  "zero normal: emission + 0.1 + 0.05 + 0.1 * 0.2, no diffuse, no specular, no NaN");
    LightModel two = model;
    two.two_side = true;
    const SurfacePoint back{{0, 0, 0}, {0, 0, 0}, false};
    expectShadeIs(ex02, back, m, {sun, lamp}, two, sm, {0.27, 0.17, 0.17},
                  "zero normal, two-sided back face");
  }
}

EX02_TEST(EX2_7_shade, NormalOfAnyLength) {
  // (1, 2, 2) has length 3 exactly; it must light like (1, 2, 2) / 3.
  Material m = blackMaterial();
  m.diffuse = grey(0.8f);
  m.specular = grey(0.5f);
  m.shininess = 20;
  Light light = directional({0.2f, 0.4f, 0.9f});
  light.diffuse = light.specular = grey(1);
  const SurfacePoint unit{{0.5f, -0.25f, -3}, toFloat(normalizedOrZero({1, 2, 2})), true};
  for (float length : {3.0f, 1e-3f, 1e3f}) {
    const SurfacePoint p{unit.position, toFloat(D3(1, 2, 2) * (double(length) / 3.0)), true};
    for (SpecularModel sm : {kBlinn, kPhong}) {
      LightModel model = darkModel();
      for (bool local : {false, true}) {
        model.local_viewer = local;
        expectShade(ex02, p, m, {light}, model, sm, "normal of length " + str(length));
        const Color4 a = ex02.shade(p, m, {light}, model, sm), b = ex02.shade(unit, m, {light}, model, sm);
        const ShadeExpectation e = expectedShade(unit, m, {light}, model, sm);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(a[k], b[k], 2 * e.tol[k])
              << shadeCall(p, m, {light}, model, sm) << " returned " << str(a) << " but the unit normal "
              << str(unit.normal) << " gives " << str(b) << ": the normal must be normalized";
      }
    }
  }
}

EX02_TEST(EX2_7_shade, TwoSidedLighting) {
  // The light comes from behind the surface (n = +z, l = (0, 0.6, -0.8)).
  Material m = blackMaterial();
  m.diffuse = grey(0.5f);
  m.specular = grey(1);
  m.shininess = 1;
  Light behind = directional({0, 0.6f, -0.8f});
  behind.diffuse = behind.specular = grey(1);
  LightModel one = darkModel(), two = darkModel();
  two.two_side = true;
  const SurfacePoint back{{0, 0, -2}, {0, 0, 1}, false}, front{{0, 0, -2}, {0, 0, 1}, true};
  // With -n: n.l = 0.8; h = normalize((0, 0.6, 0.2)) has (-n).h < 0, so no specular (Blinn).
  expectShadeIs(ex02, back, m, {behind}, two, kBlinn, D3(0.4),
                "two-sided, back face: lit with -n, 0.8 * 0.5");
  expectShade(ex02, back, m, {behind}, two, kPhong, "two-sided, back face: lit with -n (Phong)");
  expectShadeIs(ex02, back, m, {behind}, one, kBlinn, D3(0), "one-sided, back face: +n, n.l < 0, dark");
  expectShadeIs(ex02, front, m, {behind}, two, kBlinn, D3(0), "two-sided, front face: +n, n.l < 0, dark");
  Light ahead = directional({0, 0.6f, 0.8f});
  ahead.diffuse = ahead.specular = grey(1);
  expectShadeIs(ex02, back, m, {ahead}, two, kBlinn, D3(0), "two-sided, back face, light in front: -n, dark");
  expectShade(ex02, back, m, {ahead}, one, kBlinn, "one-sided, back face, light in front: +n, lit");
  expectShade(ex02, back, m, {ahead}, one, kPhong, "one-sided, back face, light in front: +n, lit (Phong)");
}

EX02_TEST(EX2_7_shade, LocalOrInfiniteViewer) {
  // Point (3, 0, -4): the local viewer direction is (-0.6, 0, 0.8), the
  // infinite one (0, 0, 1). n = l = +z.
  Material m = blackMaterial();
  m.specular = grey(1);
  m.shininess = 20;
  Light light = directional({0, 0, 1});
  light.specular = grey(1);
  const SurfacePoint p{{3, 0, -4}, {0, 0, 1}, true};
  LightModel infinite = darkModel(), local = darkModel();
  local.local_viewer = true;
  expectShadeIs(ex02, p, m, {light}, infinite, kBlinn, D3(1), "infinite viewer: h = n, 1^20");
  expectShadeIs(ex02, p, m, {light}, local, kBlinn, D3(std::pow(0.9, 10)),
                "local viewer: (n.h)^2 = 0.9, 0.9^10 = 0.349");
  expectShadeIs(ex02, p, m, {light}, infinite, kPhong, D3(1), "infinite viewer: r = v, 1");
  expectShadeIs(ex02, p, m, {light}, local, kPhong, D3(std::pow(0.8, 20)), "local viewer: r.v = 0.8, 0.8^20");
}

EX02_TEST(EX2_7_shade, EightLightsSum) {
  Material m = blackMaterial();
  m.diffuse = grey(1);
  std::vector<Light> lights;
  for (int i = 0; i < 8; ++i) {
    Light l = directional({0, 0, 1});
    l.diffuse = {0.1f, 0.05f, 0.02f, 1};
    lights.push_back(l);
  }
  expectShadeIs(ex02, kOrigin, m, lights, darkModel(), kBlinn, {0.8, 0.4, 0.16},
                "8 equal lights: 8 x (0.1, 0.05, 0.02)");
  lights[7].diffuse = {0.2f, 0, 0, 1};
  expectShadeIs(ex02, kOrigin, m, lights, darkModel(), kBlinn, {0.9, 0.35, 0.14}, "the 8th light counts");
  // Mixed kinds.
  Material mixed = blackMaterial();
  mixed.ambient = grey(0.1f);
  mixed.diffuse = {0.3f, 0.2f, 0.1f, 0.5f};
  mixed.specular = grey(0.2f);
  mixed.shininess = 16;
  std::vector<Light> kinds;
  for (int i = 0; i < 8; ++i) {
    const float t = static_cast<float>(i);
    Light l = i % 2 ? positional({t - 3, 2 - t * 0.5f, 1}) : directional({0.2f * t - 0.5f, 0.3f, 1});
    l.ambient = grey(0.05f * t);
    l.diffuse = {0.2f, 0.1f + 0.02f * t, 0.3f, 1};
    l.specular = grey(0.1f);
    if (i % 2) {
      l.linear_attenuation = 0.1f * t;
      l.spot_cutoff = i == 3 ? 60.0f : 180.0f;
      l.spot_direction = {0, 0, -1};
      l.spot_exponent = 3;
    }
    kinds.push_back(l);
  }
  const SurfacePoint p{{0.2f, 0.1f, -2}, {0.1f, 0.2f, 1}, true};
  LightModel model;
  for (SpecularModel sm : {kBlinn, kPhong}) {
    expectShade(ex02, p, mixed, kinds, model, sm, "8 mixed lights");
    model.local_viewer = true;
    expectShade(ex02, p, mixed, kinds, model, sm, "8 mixed lights, local viewer");
  }
}

// Random scenes against the double-precision model, kept 1e-3 away from every
// threshold (n.l = 0, the spot edge, l + v = 0) and the light off the surface.
EX02_TEST(EX2_7_shade, MatchesModelOnRandomScenes) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-5.0f, 5.0f), depth(-10.0f, -1.0f);
  const float shininess[] = {0, 1, 5, 10, 32.5f, 64, 128};
  const float cutoffs[] = {15, 45, 80, 90};
  auto color = [&] { return Color4(unit(rng()), unit(rng()), unit(rng()), unit(rng())); };
  int failures = 0, cases = 0;
  for (int attempt = 0; cases < 400 && attempt < 5000 && failures < 10; ++attempt) {
    Material m;
    m.ambient = color() * 0.5f;
    m.diffuse = color();
    m.specular = color();
    m.emission = color() * 0.2f;
    m.shininess = shininess[attempt % std::size(shininess)];
    LightModel model;
    model.ambient = color() * 0.3f;
    model.local_viewer = attempt % 3 == 0;
    model.two_side = attempt % 4 == 0;
    const SpecularModel sm = attempt % 2 ? kBlinn : kPhong;
    const SurfacePoint p{{coord(rng()) * 0.5f, coord(rng()) * 0.5f, depth(rng())},
                         randomUnit() * (0.1f + 3.0f * unit(rng())),
                         attempt % 5 != 0};
    D3 n = normalizedOrZero(dbl(p.normal));
    if (model.two_side && !p.front_facing) n = -n;
    const D3 v = model.local_viewer ? normalizedOrZero(-dbl(p.position)) : D3(0, 0, 1);
    std::vector<Light> lights(1 + attempt % 8);
    bool near_threshold = false;
    for (Light& l : lights) {
      l.ambient = color() * 0.3f;
      l.diffuse = color() * 0.6f;
      l.specular = color() * 0.6f;
      D3 to_light;
      if (unit(rng()) < 0.4f) {
        l.position = Vec4(randomUnit() * (0.5f + unit(rng())), 0);
        to_light = dbl(Vec3(l.position));
      } else {
        l.position = Vec4(coord(rng()), coord(rng()), coord(rng()), unit(rng()) < 0.2f ? 2.0f : 1.0f);
        l.constant_attenuation = unit(rng()) < 0.3f ? 0.0f : 0.5f + unit(rng());
        l.linear_attenuation = unit(rng()) * 0.3f;
        l.quadratic_attenuation = unit(rng()) * 0.1f + (l.constant_attenuation == 0 ? 0.05f : 0.0f);
        to_light = dbl(Vec3(l.position)) / double(l.position.w) - dbl(p.position);
        if (glm::length(to_light) < 1e-2) near_threshold = true;
        if (unit(rng()) < 0.5f) {
          l.spot_cutoff = cutoffs[attempt % std::size(cutoffs)];
          l.spot_exponent = unit(rng()) < 0.3f ? 0.0f : 30.0f * unit(rng());
          l.spot_direction =
              toFloat(normalizedOrZero(dbl(p.position) - dbl(Vec3(l.position)) / double(l.position.w)) +
                      dbl(randomUnit()) * 0.5) *
              (0.5f + unit(rng()));
          const double c = glm::dot(-normalizedOrZero(to_light), normalizedOrZero(dbl(l.spot_direction)));
          if (std::fabs(c - cosCutoff(l.spot_cutoff)) < 1e-3) near_threshold = true;
        }
      }
      const D3 ld = normalizedOrZero(to_light);
      if (std::fabs(glm::dot(n, ld)) < 1e-3 || glm::length(ld + v) < 1e-3) near_threshold = true;
    }
    if (near_threshold) continue;
    ++cases;
    if (!expectShade(ex02, p, m, lights, model, sm, "random scene " + std::to_string(attempt))) ++failures;
  }
  EXPECT_GE(cases, 200) << "test error: too few random scenes away from the thresholds";
}

}  // namespace
}  // namespace shadelab::lighting_test

// EX2.16 colorMaterial: which material colors the vertex color replaces.
// A replacement is a copy, so every check is exact, bit for bit, at the
// extremes too (a NaN or an infinite color travels unchanged, as GL copies it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

using Mode = ColorMaterialMode;

bool sameBits(const Color4& a, const Color4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::None: return "None";
    case Mode::Ambient: return "Ambient";
    case Mode::Diffuse: return "Diffuse";
    case Mode::Specular: return "Specular";
    case Mode::Emission: return "Emission";
    case Mode::AmbientAndDiffuse: return "AmbientAndDiffuse";
  }
  return "?";
}

// A material whose five fields are all different from each other and from the colors below.
Material distinctMaterial() {
  Material m;
  m.ambient = {0.11f, 0.12f, 0.13f, 0.14f};
  m.diffuse = {0.21f, 0.22f, 0.23f, 0.24f};
  m.specular = {0.31f, 0.32f, 0.33f, 0.34f};
  m.emission = {0.41f, 0.42f, 0.43f, 0.44f};
  m.shininess = 37.5f;
  return m;
}

// Checks every field of colorMaterial(m, c, mode): the tracked ones are c, the rest m's.
void expectTracks(const Ex02Table& ex02, const Material& m, const Color4& c, Mode mode) {
  const bool ambient = mode == Mode::Ambient || mode == Mode::AmbientAndDiffuse;
  const bool diffuse = mode == Mode::Diffuse || mode == Mode::AmbientAndDiffuse;
  const Material got = ex02.colorMaterial(m, c, mode);
  const std::string call = std::string("colorMaterial(material, ") + str(c) + ", " + modeName(mode) + ")";
  const auto check = [&](const char* field, const Color4& value, const Color4& original, bool tracked) {
    const Color4& want = tracked ? c : original;
    EXPECT_TRUE(sameBits(value, want)) << call << "." << field << " = " << str(value) << ", expected "
                                       << str(want) << (tracked ? " (the vertex color: this mode tracks it)"
                                                                : " (the material's: this mode keeps it)");
  };
  check("ambient", got.ambient, m.ambient, ambient);
  check("diffuse", got.diffuse, m.diffuse, diffuse);
  check("specular", got.specular, m.specular, mode == Mode::Specular);
  check("emission", got.emission, m.emission, mode == Mode::Emission);
  EXPECT_TRUE(std::memcmp(&got.shininess, &m.shininess, sizeof m.shininess) == 0)
      << call << ".shininess = " << str(got.shininess) << ", expected " << str(m.shininess)
      << " (no mode tracks the shininess)";
}

constexpr Mode kModes[] = {Mode::None,     Mode::Ambient,  Mode::Diffuse,
                           Mode::Specular, Mode::Emission, Mode::AmbientAndDiffuse};

EX02_TEST(EX2_16_colorMaterial, EachModeReplacesItsColorsAndKeepsTheRest) {
  for (Mode mode : kModes) expectTracks(ex02, distinctMaterial(), {0.9f, 0.5f, 0.1f, 0.75f}, mode);
}

EX02_TEST(EX2_16_colorMaterial, NoneIgnoresTheVertexColor) {
  // Under lighting without GL_COLOR_MATERIAL, glColor changes nothing.
  const Material m = distinctMaterial();
  for (const Color4& c : {Color4(1, 0, 0, 1), Color4(0), Color4(1)}) expectTracks(ex02, m, c, Mode::None);
}

EX02_TEST(EX2_16_colorMaterial, AlphaTravelsWithTheColor) {
  // The lit alpha is the diffuse alpha, so a translucent glColor makes a translucent object.
  expectTracks(ex02, distinctMaterial(), {0.2f, 0.4f, 0.6f, 0.0f}, Mode::Diffuse);
  expectTracks(ex02, distinctMaterial(), {0.2f, 0.4f, 0.6f, 0.5f}, Mode::AmbientAndDiffuse);
}

EX02_TEST(EX2_16_colorMaterial, ExtremeColorsAreCopiedUnchanged) {
  // Nothing is clamped at this stage: GL clamps the lit color, not the material.
  const float inf = Limits::infinity(), nan = Limits::quiet_NaN();
  for (const Color4& c : {Color4(-1, 2, 1e30f, -0.0f), Color4(inf, -inf, nan, 1), Color4(Limits::denorm_min())})
    for (Mode mode : kModes) expectTracks(ex02, distinctMaterial(), c, mode);
}

EX02_TEST(EX2_16_colorMaterial, TheDefaultMaterialIsKeptWhereNotTracked) {
  // GL's default material (0.2 ambient, 0.8 diffuse, no specular or emission).
  for (Mode mode : kModes) expectTracks(ex02, Material{}, {0.3f, 0.6f, 0.9f, 1}, mode);
}

}  // namespace
}  // namespace shadelab::lighting_test

// EX2.18 lookMaterial: the materials practical. Which coefficients give a look
// is the scenes' question (a perceptual bound, docs/grading.md "Looks"); these
// tests check only the contract every answer keeps, since GL would refuse or
// misread anything else: every colour component finite and in [0, 1], alpha 1,
// shininess in [0, 128], for each of the five looks, and the same material
// every time a look is asked for (the framework asks once per scene).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

constexpr MaterialLook kLooks[] = {MaterialLook::Gold, MaterialLook::Silver, MaterialLook::RedPlastic,
                                   MaterialLook::WhitePlastic, MaterialLook::Clay};
const char* lookName(MaterialLook look) {
  switch (look) {
    case MaterialLook::Gold: return "gold";
    case MaterialLook::Silver: return "silver";
    case MaterialLook::RedPlastic: return "red_plastic";
    case MaterialLook::WhitePlastic: return "white_plastic";
    case MaterialLook::Clay: return "clay";
  }
  return "?";
}

EX02_TEST(EX2_18_lookMaterial, EveryLookIsAMaterialGlAccepts) {
  for (MaterialLook look : kLooks) {
    const Material m = ex02.lookMaterial(look);
    const std::pair<const char*, Color4> colours[] = {
        {"ambient", m.ambient}, {"diffuse", m.diffuse}, {"specular", m.specular}, {"emission", m.emission}};
    for (const auto& [name, c] : colours) {
      for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(c[i] >= 0 && c[i] <= 1) << lookName(look) << ": " << name << "[" << i << "] = " << c[i]
                                            << " (colours are in [0, 1])";
      EXPECT_EQ(c.a, 1.0f) << lookName(look) << ": " << name << " alpha (an opaque material has alpha 1)";
    }
    EXPECT_TRUE(m.shininess >= 0 && m.shininess <= 128)
        << lookName(look) << ": shininess " << m.shininess << " (GL accepts [0, 128])";
  }
}

EX02_TEST(EX2_18_lookMaterial, ALookIsTheSameMaterialEachTime) {
  for (MaterialLook look : kLooks) {
    const Material first = ex02.lookMaterial(look), second = ex02.lookMaterial(look);
    EXPECT_EQ(std::memcmp(&first, &second, sizeof first), 0) << lookName(look) << " changed between two calls";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

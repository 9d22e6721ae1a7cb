// EX3.10 textureEnvironment: Modulate, Replace and Decal.
#include <string>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

void expectEnv(const Ex03Table& ex03, EnvMode mode, const Color4& f, const Color4& c, const D4& expected,
               const std::string& why) {
  expectColor(ex03.textureEnvironment(mode, f, c), expected, kBlendTol,
              std::string("textureEnvironment(") + str(mode) + ", fragment = " + str(f) + ", texel = " + str(c) + ")",
              why);
}

EX03_TEST(EX3_10_textureEnvironment, Modulate) {
  expectEnv(ex03, EnvMode::Modulate, {0.5f, 1, 0.25f, 0.5f}, {0.5f, 0.5f, 1, 0.5f}, {0.25, 0.5, 0.25, 0.25},
            "f c per component, alpha too: 0.5 x 0.5 = 0.25");
  expectEnv(ex03, EnvMode::Modulate, {1, 1, 1, 1}, {0.2f, 0.4f, 0.6f, 0}, dbl(Color4(0.2f, 0.4f, 0.6f, 0)),
            "white fragment: the texel; a transparent texel makes alpha 0");
  expectEnv(ex03, EnvMode::Modulate, {0.3f, 0.6f, 0.9f, 0.7f}, {1, 1, 1, 1}, dbl(Color4(0.3f, 0.6f, 0.9f, 0.7f)),
            "white texel: the fragment");
}

EX03_TEST(EX3_10_textureEnvironment, Replace) {
  expectEnv(ex03, EnvMode::Replace, {0.5f, 1, 0.25f, 0.5f}, {0.2f, 0.4f, 0.6f, 0.8f},
            dbl(Color4(0.2f, 0.4f, 0.6f, 0.8f)), "the texel, alpha included");
  expectEnv(ex03, EnvMode::Replace, {0.5f, 1, 0.25f, 1}, {0.2f, 0.4f, 0.6f, 0}, dbl(Color4(0.2f, 0.4f, 0.6f, 0)),
            "the texel's alpha 0, not the fragment's 1");
}

EX03_TEST(EX3_10_textureEnvironment, Decal) {
  const Color4 f(0.1f, 0.5f, 0.9f, 0.6f);
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0, 0}, dbl(f), "texel alpha 0: the fragment, unchanged");
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0.5f, 1}, {1, 0, 0.5, f.a},
            "texel alpha 1: the texel's color, the fragment's alpha");
  expectEnv(ex03, EnvMode::Decal, f, {1, 0, 0.5f, 0.25f},
            {0.75 * f.r + 0.25, 0.75 * f.g, 0.75 * f.b + 0.125, f.a},
            "texel alpha 1/4: f (1 - 1/4) + c 1/4, the fragment's alpha");
}

EX03_TEST(EX3_10_textureEnvironment, RandomMatchesFormulas) {
  auto color = [] { return Color4(uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)); };
  for (int n = 0; n < 300; ++n) {
    const Color4 f = color(), c = color();
    const D4 fd = dbl(f), cd = dbl(c);
    expectEnv(ex03, EnvMode::Modulate, f, c, fd * cd, "(f.rgb c.rgb, f.a c.a)");
    expectEnv(ex03, EnvMode::Replace, f, c, cd, "c");
    const glm::dvec3 rgb = glm::dvec3(fd) * (1 - cd.w) + glm::dvec3(cd) * cd.w;
    expectEnv(ex03, EnvMode::Decal, f, c, D4(rgb, fd.w), "(f.rgb (1 - c.a) + c.rgb c.a, f.a)");
  }
}

}  // namespace
}  // namespace shadelab::texture_test

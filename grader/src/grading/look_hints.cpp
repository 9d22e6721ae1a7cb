#include "shadelab/grader/look_hints.h"

#include "shadelab/scene_names.h"

#include <algorithm>
#include <cstdio>

namespace shadelab::grader {

namespace {

float largest(const Color4& c) { return std::max({c.r, c.g, c.b}); }

// How coloured an rgb is: 0 for a grey, 1 for a pure hue.
float saturation(const Color4& c) {
  const float top = largest(c);
  return top > 0 ? (top - std::min({c.r, c.g, c.b})) / top : 0;
}

std::string rgb(const Color4& c) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2g, %.2g, %.2g)", c.r, c.g, c.b);
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

std::vector<std::string> lookHints(const LookMaterial& look) {
  const Material& m = look.material;
  const std::string name = std::string(scene_names::nameOf(scene_names::kMaterialLooks, look.look)) + ": ";
  std::vector<std::string> hints;
  // The lecture's suggestions, for every look.
  const char* channels[] = {"red", "green", "blue"};
  for (int i = 0; i < 3; ++i)
    if (const float sum = m.ambient[i] + m.diffuse[i] + m.specular[i]; sum >= 1) {
      hints.push_back(name + "ambient + diffuse + specular is " + number(sum) + " in " + channels[i] +
                      "; the lecture keeps m_a + m_d + m_s below 1 (a surface reflects less light than it receives)");
      break;
    }
  if (largest(m.ambient) > 0.2f)
    hints.push_back(name + "ambient " + rgb(m.ambient) + " is large; the lecture suggests a small m_a, about 0.1");
  if (m.shininess > 100)
    hints.push_back(name + "shininess " + number(m.shininess) + "; the lecture suggests trying values in [0, 100]");

  // The lecture's table: which look is which kind of material.
  const bool metal = look.look == MaterialLook::Gold || look.look == MaterialLook::Silver;
  const bool plastic = look.look == MaterialLook::RedPlastic || look.look == MaterialLook::WhitePlastic;
  if (metal) {
    if (largest(m.specular) <= largest(m.diffuse))
      hints.push_back(name + "specular " + rgb(m.specular) + " is no larger than diffuse " + rgb(m.diffuse) +
                      "; a metal's diffuse is small and its specular large (the lecture's table)");
    if (saturation(m.diffuse) > 0.2f && saturation(m.specular) < 0.5f * saturation(m.diffuse))
      hints.push_back(name + "specular " + rgb(m.specular) + " is greyer than the metal " + rgb(m.diffuse) +
                      "; a metal's highlight has the metal's colour (a grey one is a plastic's)");
    if (m.shininess < 20)
      hints.push_back(name + "shininess " + number(m.shininess) + " is low; a metal's is large (a tight highlight)");
  } else if (plastic) {
    if (saturation(m.specular) > 0.2f)
      hints.push_back(name + "specular " + rgb(m.specular) + " is coloured; a plastic's highlight has the light's "
                      "colour, so its specular is grey or white (a coloured one is a metal's)");
    if (largest(m.specular) == 0)
      hints.push_back(name + "specular is 0; a plastic has a highlight (medium specular, medium shininess)");
  } else if (largest(m.specular) > 0.05f) {
    hints.push_back(name + "specular " + rgb(m.specular) + "; clay has no highlight: specular 0 (the lecture's table)");
  }
  return hints;
}

}  // namespace shadelab::grader

// The materials practical answered with the wrong kind of material for each
// look (tests/e2e/looks_test.cpp): gold is the lecture's own example material
// (its "OpenGL syntax: material properties" slide: a yellow diffuse under a
// white specular, shininess 100, a green emission), silver a plastic, the
// plastics a metal and clay, clay a plastic. Each must fail its scene, with a
// hint that names the lecture's rule it breaks. Only EX2.18 is written: the
// look scenes call nothing else.
#include "shadelab/api/ex02_lighting.h"

namespace shadelab::ex02 {

Material lookMaterial(MaterialLook look) {
  switch (look) {
    case MaterialLook::Gold:
      return {{0.2f, 0.2f, 0.2f, 1}, {1.0f, 0.8f, 0.0f, 1}, {1, 1, 1, 1}, {0.0f, 0.8f, 0.2f, 1}, 100};
    case MaterialLook::Silver:  // a grey plastic: large diffuse, small specular, a broad highlight
      return {{0.1f, 0.1f, 0.1f, 1}, {0.6f, 0.6f, 0.6f, 1}, {0.25f, 0.25f, 0.25f, 1}, {0, 0, 0, 1}, 10};
    case MaterialLook::RedPlastic:  // a red metal: the highlight red too
      return {{0.09f, 0.01f, 0.01f, 1}, {0.3f, 0.03f, 0.02f, 1}, {0.55f, 0.05f, 0.04f, 1}, {0, 0, 0, 1}, 60};
    case MaterialLook::WhitePlastic:  // white clay: no highlight
      return {{0.1f, 0.1f, 0.1f, 1}, {0.85f, 0.85f, 0.85f, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, 0};
    case MaterialLook::Clay:  // a terracotta plastic: a white highlight
      return {{0.07f, 0.04f, 0.03f, 1}, {0.55f, 0.32f, 0.21f, 1}, {0.35f, 0.35f, 0.35f, 1}, {0, 0, 0, 1}, 30};
  }
  return {};
}

}  // namespace shadelab::ex02

// Materials the contract of EX2.18 refuses (tests/e2e/looks_test.cpp): a NaN,
// a colour above 1, a negative one, a shininess GL would refuse. Each must
// cost its look's scene its points with a message naming the look and what is
// wrong, never a crash or a silently clamped render.
#include "shadelab/api/ex02_lighting.h"

#include <limits>

namespace shadelab::ex02 {

Material lookMaterial(MaterialLook look) {
  Material m;
  switch (look) {
    case MaterialLook::Gold: m.diffuse.g = std::numeric_limits<float>::quiet_NaN(); break;
    case MaterialLook::Silver: m.shininess = 200; break;
    case MaterialLook::RedPlastic: m.specular = {1.5f, 0, 0, 1}; break;
    case MaterialLook::WhitePlastic: m.ambient = {-0.1f, 0, 0, 1}; break;
    case MaterialLook::Clay: m.emission.b = std::numeric_limits<float>::infinity(); break;
  }
  return m;
}

}  // namespace shadelab::ex02

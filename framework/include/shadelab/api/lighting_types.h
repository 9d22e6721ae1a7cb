// Materials, lights and the light model as OpenGL 2.1 defines them, with GL's
// defaults (docs/gl-numerics.md §1.6). Students may read this.
#pragma once

#include "shadelab/api/types.h"

namespace shadelab {

struct Material {
  Color4 ambient{0.2f, 0.2f, 0.2f, 1};
  Color4 diffuse{0.8f, 0.8f, 0.8f, 1};
  Color4 specular{0, 0, 0, 1};
  Color4 emission{0, 0, 0, 1};
  float shininess = 0;  // [0,128]
};

struct Light {
  // w = 0: a directional light toward (x, y, z); w != 0: a light at (x, y, z) / w.
  // Scene files give it in world space; the exercise functions receive it in
  // eye space (glLightfv transforms it by the modelview, which holds the camera).
  Vec4 position{0, 0, 1, 0};
  Color4 ambient{0, 0, 0, 1};
  Color4 diffuse{0, 0, 0, 1};   // loadScene sets LIGHT0's to 1 when omitted, as GL does
  Color4 specular{0, 0, 0, 1};  // likewise
  Vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0;  // [0,128]
  float spot_cutoff = 180;  // [0,90] or 180
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;  // >= 0
};

// Which material colors follow the current glColor (glColorMaterial's mode).
// None: GL_COLOR_MATERIAL is off, so under lighting glColor is ignored.
enum class ColorMaterialMode { None, Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };

// The looks of the lecture's materials practical (TP3, EX2.18): a metal, a
// plastic and clay, by name.
enum class MaterialLook { Gold, Silver, RedPlastic, WhitePlastic, Clay };

struct LightModel {
  Color4 ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false;
  bool two_side = false;
};

}  // namespace shadelab

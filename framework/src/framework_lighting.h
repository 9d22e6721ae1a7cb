// Framework internals: students need not read this.
// The materials practical (EX2.18): a scene whose objects have a "look" is lit
// by OpenGL through the framework's own calls, with the student's coefficients,
// so that it grades those coefficients and nothing else of exercise 02.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/implementation.h"
#include "shadelab/render.h"
#include "shadelab/scene.h"

#include <vector>

namespace shadelab::detail {

// A copy of `scene` whose objects with a look carry the student's lookMaterial (or
// their look_trial, the viewer's sliders),
// asked once per look; `looks` receives each look and what came back. Throws
// StudentError for a material outside the contract (a colour outside [0, 1] or
// not finite, shininess outside [0, 128]: GL would refuse or misread it).
Scene withLookMaterials(const Scene& scene, const Ex02Table& ex, std::vector<LookMaterial>& looks);

// What EX2.11-EX2.15 do, done by the framework: lighting, the light model, the
// lights (with `view` on the modelview stack), then per object its material
// and its mesh with normals, GL_NORMALIZE on.
void drawFrameworkLit(const GlApi& gl, const Scene& scene, const Mat4& view);

}  // namespace shadelab::detail

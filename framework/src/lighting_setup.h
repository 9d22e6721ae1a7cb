// Framework internals: students need not read this.
// What every lit pipeline does before shading: compute the normals a scene asks
// the student for, and move the lights into eye space as glLightfv would.
#pragma once

#include "shadelab/implementation.h"
#include "shadelab/scene.h"

#include <vector>

namespace shadelab::detail {

// A copy of `scene` whose objects with "normals": "face" | "smooth" carry the
// normals the student's faceNormal (EX2.8) / smoothNormals (EX2.9) computed.
// Face normals need their own vertices, so those meshes are unshared first.
Scene withStudentNormals(const Scene& scene, const Ex02Table& ex);

// The normal matrix for one object's modelview. Where its upper 3x3 is a
// rotation (a rigid motion, the view included), that 3x3 is its own inverse
// transpose; where it is a rotation times a uniform scale s, the inverse
// transpose is the 3x3 over s^2. The framework uses those, so only a scene
// whose objects are scaled unevenly or sheared needs the student's
// normalMatrix (EX2.10). Supplying them gives nothing of EX2.10 away: the task
// is the general case.
Mat3 normalMatrixFor(const Mat4& modelview, const Ex02Table& ex);

// Light positions through the view matrix, spot directions through its upper 3x3:
// exactly what GL does to glLightfv(GL_POSITION / GL_SPOT_DIRECTION) when the
// view is on the modelview stack (docs/gl-numerics.md §1.5).
std::vector<Light> eyeSpaceLights(const Scene& scene);

}  // namespace shadelab::detail

// Framework internals: students need not read this.
// Renders a scene with one implementation through the scene's pipeline.
#pragma once

#include "shadelab/gl_context.h"
#include "shadelab/image.h"
#include "shadelab/implementation.h"
#include "shadelab/scene.h"

#include <string>
#include <vector>

namespace shadelab {

struct RenderResult {
  Image image;                          // 8-bit values as floats k/255, row 0 at the top
  double milliseconds = 0;              // drawing + shading + read-back, without context creation
  GlInfo gl;                            // the context that rendered it
  std::vector<std::string> gl_errors;   // glGetError codes left by the student's GL calls
};

// A fresh GL context per call: whatever state a student's code leaves behind
// cannot leak into the next scene. Exceptions from student code (NotImplemented
// included) propagate to the caller.
RenderResult renderScene(const Scene& scene, const Implementation& impl);

}  // namespace shadelab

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

// Non-finite or negative values in the student's float output (phong pipeline),
// counted before the 8-bit framebuffer would hide them: numerical stability is
// graded, not clamped away.
struct NumericIssues {
  long nan = 0, inf = 0, negative = 0;  // channel values (negative: below -0.5/255)
  int first_x = -1, first_y = -1;       // the first pixel with any of them, row 0 at the top
  bool any() const { return nan + inf + negative > 0; }
};

// A look of the materials practical and the material the student gave it (EX2.18).
struct LookMaterial {
  MaterialLook look = MaterialLook::Gold;
  Material material;
};

struct RenderResult {
  Image image;                          // 8-bit values as floats k/255, row 0 at the top
  double milliseconds = 0;              // drawing + shading + read-back, without context creation
  double cpu_milliseconds = 0;          // CPU time of the whole process (llvmpipe's threads too) over the same span
  GlInfo gl;                            // the context that rendered it
  std::vector<std::string> gl_errors;   // glGetError codes left by the student's GL calls
  NumericIssues numeric;
  std::vector<LookMaterial> looks;      // scenes with looks: what lookMaterial returned, once per look
};

NumericIssues findNumericIssues(const Image& image);

// A fresh GL context per call: whatever state a student's code leaves behind
// cannot leak into the next scene. Exceptions from student code (NotImplemented
// included) propagate to the caller.
RenderResult renderScene(const Scene& scene, const Implementation& impl);

// One small triangle drawn by the framework alone (no student code), so that
// the renderer's one-time start-up in a process (llvmpipe initialises LLVM and
// compiles its first shaders: about 30 ms) is not counted in the render time
// of the first scene a render engine draws.
void warmUpRenderer();

}  // namespace shadelab

// One render of a scene with an implementation in this process, the student
// code's failures caught and named: not implemented, a broken contract, a GL
// failure, an allocation that failed, any other exception. The worker's child
// (isolation/fork_engine.cpp) and the viewer (viewer/src/viewer_state.cpp) both
// render through it, so the window says what the report says.
#pragma once

#include "shadelab/grader/worker.h"
#include "shadelab/implementation.h"
#include "shadelab/render.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <string>

namespace shadelab::grader {

struct CaughtRender {
  Outcome outcome = Outcome::FrameworkError;  // Rendered, NotImplemented, StudentError, FrameworkError or OutOfMemory
  std::string message;                        // why, in words, when not Rendered
  RenderResult render;                        // the image and its facts, when Rendered
};

// `address_space_bytes`: the process's address-space limit, named when an
// allocation fails (0: none is named).
CaughtRender renderCaught(const Scene& scene, const Implementation& implementation,
                          std::uint64_t address_space_bytes = 0);

}  // namespace shadelab::grader

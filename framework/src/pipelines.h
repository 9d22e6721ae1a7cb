// Framework internals: students need not read this.
// The pipelines (docs/architecture.md §3). Each draws `scene` into a fresh context.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/image.h"
#include "shadelab/implementation.h"
#include "shadelab/scene.h"

#include <string>
#include <vector>

namespace shadelab::detail {

// gl: the student's GL-track functions draw; GL shades. Returns the 8-bit image.
Image renderGlPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl,
                       std::vector<std::string>& gl_errors);

// gouraud: the student's shade() per vertex; GL interpolates. Returns the 8-bit image.
Image renderGouraudPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl);

// phong: GL rasterizes a G-buffer; the student's C++ shades every pixel.
// Returns the unclamped float image the student produced (background included).
Image renderPhongPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl);

}  // namespace shadelab::detail

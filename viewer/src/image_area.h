// The left of the window: the render, the reference, the heatmap or the split
// view at the chosen zoom, a message where a picture is missing, the last
// action's result under it, and the compiler's output over it after a failed build.
#pragma once

#include "viewer_state.h"
#include "window_gl.h"

namespace shadelab::viewer {

// The pictures the window shows, uploaded from the state's images.
struct ShownTextures {
  WindowTexture actual, expected, heat;
};

// Where the scene's image is drawn in the window, and at what zoom.
struct ImageRect {
  float x = 0, y = 0, scale = 1;
};

// A width x height image centered in the area: `zoom` when above 0, else the
// largest integer zoom (1..4) that fits, or smaller than 1 when even 1 does not.
ImageRect imageRectFor(int width, int height, float area_width, float area_height, int zoom);

void drawImageArea(const ViewerState& state, const ShownTextures& textures, const ImageRect& rect,
                   float area_height);

// The build's output (errors red, warnings yellow) over the image area.
void drawBuildOutput(const ViewerState& state, float window_width, float window_height);

}  // namespace shadelab::viewer

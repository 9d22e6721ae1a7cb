// The panel on the right of the window: one function per section, top to
// bottom (docs/viewer.md lists what each shows). Widgets act on the
// ViewerState; the panel keeps only what is its own.
#pragma once

#include "viewer_state.h"

#include <string>

namespace shadelab::viewer {

struct PanelState {
  std::string save_path;  // the "save as JSON" field
  std::string save_for;   // the scene save_path was made for
  // Where the first shininess slider is (x, y, width, height), for tests that
  // drive the window with synthetic input.
  float shininess_widget[4] = {0, 0, 0, 0};
};

// The whole panel, at the window's right edge.
void drawPanel(ViewerState& state, PanelState& panel, float window_width, float window_height);

}  // namespace shadelab::viewer

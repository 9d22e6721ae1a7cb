// The window's layout and colors, shared by the panel and the image area.
#pragma once

#include <imgui.h>

namespace shadelab::viewer {

constexpr float kPanelWidth = 400;  // the panel on the right; the image area is the rest
inline const ImVec4 kRed(1.0f, 0.42f, 0.38f, 1), kGreen(0.45f, 0.9f, 0.45f, 1), kYellow(1, 0.85f, 0.3f, 1),
    kGray(0.65f, 0.65f, 0.65f, 1);

}  // namespace shadelab::viewer

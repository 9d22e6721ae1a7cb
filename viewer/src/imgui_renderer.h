// Draws Dear ImGui's ImDrawData with GL 1.1 client arrays through the window's
// pointer table (window_gl.h). ImGui's own opengl2 backend calls plain gl*,
// which in this process would reach libOSMesa instead of the window.
#pragma once

#include "window_gl.h"

#include <imgui.h>

#include <cstdint>

namespace shadelab::viewer {

class ImGuiRenderer {
 public:
  // With the window's context current.
  explicit ImGuiRenderer(const WindowGl& gl);
  ~ImGuiRenderer();  // also with the window's context current
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  void render(const ImDrawData* data) const;

 private:
  void setupState(const ImDrawData* data, int fb_width, int fb_height) const;
  const WindowGl& gl_;
  WindowTexture font_;
};

// The ImTextureID ImGui::Image and AddImage take for a window texture.
inline ImTextureID textureId(const WindowTexture& texture) {
  return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture.id()));
}

}  // namespace shadelab::viewer

#include "imgui_renderer.h"

#include <cstddef>
#include <cstdint>

namespace shadelab::viewer {

ImGuiRenderer::ImGuiRenderer(const WindowGl& gl) : gl_(gl) {
  ImGuiIO& io = ImGui::GetIO();
  io.BackendRendererName = "shadelab_window_gl";
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  font_.upload(gl_, width, height, pixels);
  // The font atlas is sampled at fractional positions too: linear, as ImGui expects.
  gl_.glBindTexture(GL_TEXTURE_2D, font_.id());
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.glBindTexture(GL_TEXTURE_2D, 0);
  io.Fonts->SetTexID(textureId(font_));
}

ImGuiRenderer::~ImGuiRenderer() {
  font_.destroy(gl_);
  ImGui::GetIO().Fonts->SetTexID(nullptr);
}

void ImGuiRenderer::setupState(const ImDrawData* data, int fb_width, int fb_height) const {
  gl_.glEnable(GL_BLEND);
  gl_.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.glDisable(GL_CULL_FACE);
  gl_.glDisable(GL_DEPTH_TEST);
  gl_.glDisable(GL_STENCIL_TEST);
  gl_.glDisable(GL_LIGHTING);
  gl_.glDisable(GL_COLOR_MATERIAL);
  gl_.glEnable(GL_SCISSOR_TEST);
  gl_.glEnableClientState(GL_VERTEX_ARRAY);
  gl_.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.glEnableClientState(GL_COLOR_ARRAY);
  gl_.glDisableClientState(GL_NORMAL_ARRAY);
  gl_.glEnable(GL_TEXTURE_2D);
  gl_.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl_.glShadeModel(GL_SMOOTH);
  gl_.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl_.glViewport(0, 0, fb_width, fb_height);
  gl_.glMatrixMode(GL_PROJECTION);
  gl_.glLoadIdentity();
  const ImVec2 pos = data->DisplayPos, size = data->DisplaySize;
  gl_.glOrtho(pos.x, pos.x + size.x, pos.y + size.y, pos.y, -1.0, 1.0);
  gl_.glMatrixMode(GL_MODELVIEW);
  gl_.glLoadIdentity();
}

void ImGuiRenderer::render(const ImDrawData* data) const {
  const int fb_width = int(data->DisplaySize.x * data->FramebufferScale.x);
  const int fb_height = int(data->DisplaySize.y * data->FramebufferScale.y);
  if (fb_width <= 0 || fb_height <= 0) return;
  gl_.glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TRANSFORM_BIT | GL_SCISSOR_BIT | GL_VIEWPORT_BIT |
                   GL_POLYGON_BIT | GL_LIGHTING_BIT | GL_TEXTURE_BIT);
  gl_.glMatrixMode(GL_PROJECTION);
  gl_.glPushMatrix();
  gl_.glMatrixMode(GL_MODELVIEW);
  gl_.glPushMatrix();
  setupState(data, fb_width, fb_height);

  const ImVec2 clip_offset = data->DisplayPos, clip_scale = data->FramebufferScale;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    const ImDrawVert* vertices = list->VtxBuffer.Data;
    const ImDrawIdx* indices = list->IdxBuffer.Data;
    for (int c = 0; c < list->CmdBuffer.Size; ++c) {
      const ImDrawCmd* cmd = &list->CmdBuffer[c];
      if (cmd->UserCallback != nullptr) {
        if (cmd->UserCallback == ImDrawCallback_ResetRenderState) setupState(data, fb_width, fb_height);
        else cmd->UserCallback(list, cmd);
        continue;
      }
      const float x0 = (cmd->ClipRect.x - clip_offset.x) * clip_scale.x;
      const float y0 = (cmd->ClipRect.y - clip_offset.y) * clip_scale.y;
      const float x1 = (cmd->ClipRect.z - clip_offset.x) * clip_scale.x;
      const float y1 = (cmd->ClipRect.w - clip_offset.y) * clip_scale.y;
      if (x1 <= x0 || y1 <= y0) continue;
      gl_.glScissor(int(x0), int(float(fb_height) - y1), int(x1 - x0), int(y1 - y0));
      const ImDrawVert* v = vertices + cmd->VtxOffset;
      gl_.glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), reinterpret_cast<const char*>(v) + offsetof(ImDrawVert, pos));
      gl_.glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), reinterpret_cast<const char*>(v) + offsetof(ImDrawVert, uv));
      gl_.glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), reinterpret_cast<const char*>(v) + offsetof(ImDrawVert, col));
      gl_.glBindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<std::intptr_t>(cmd->GetTexID())));
      gl_.glDrawElements(GL_TRIANGLES, GLsizei(cmd->ElemCount),
                         sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT, indices + cmd->IdxOffset);
    }
  }

  gl_.glDisableClientState(GL_COLOR_ARRAY);
  gl_.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.glDisableClientState(GL_VERTEX_ARRAY);
  gl_.glBindTexture(GL_TEXTURE_2D, 0);
  gl_.glMatrixMode(GL_MODELVIEW);
  gl_.glPopMatrix();
  gl_.glMatrixMode(GL_PROJECTION);
  gl_.glPopMatrix();
  gl_.glPopAttrib();
}

}  // namespace shadelab::viewer

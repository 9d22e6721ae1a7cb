#include "image_area.h"

#include "imgui_renderer.h"
#include "viewer_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shadelab::viewer {

ImageRect imageRectFor(int width, int height, float area_w, float area_h, int zoom) {
  const float w = float(width), h = float(height);
  float scale = float(zoom);
  if (scale <= 0) {
    scale = std::floor(std::min(area_w / w, area_h / h));
    scale = std::clamp(scale, 1.0f, 4.0f);
    if (w > area_w || h > area_h) scale = std::min(area_w / w, area_h / h);
  }
  ImageRect r;
  r.scale = scale;
  r.x = std::floor(std::max(0.0f, (area_w - w * scale) / 2));
  r.y = std::floor(std::max(0.0f, (area_h - h * scale) / 2));
  return r;
}

void drawImageArea(const ViewerState& state, const ShownTextures& textures, const ImageRect& rect,
                   float area_h) {
  const SceneSlot& s = state.slot();
  const Shown& shown = state.shown();
  const int w = s.loaded ? s.edited.width : 256, h = s.loaded ? s.edited.height : 256;
  const ImVec2 p0(rect.x, rect.y), p1(rect.x + float(w) * rect.scale, rect.y + float(h) * rect.scale);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();

  // A message instead of a picture, over the part [u0, u1] of the image's width.
  const auto message = [&](const std::string& text, ImU32 color, float u0 = 0, float u1 = 1) {
    const float x0 = p0.x + u0 * (p1.x - p0.x), x1 = p0.x + u1 * (p1.x - p0.x);
    draw->AddRectFilled(ImVec2(x0, p0.y), ImVec2(x1, p1.y), IM_COL32(40, 40, 46, 255));
    draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(x0 + 12, p0.y + 16), color, text.c_str(), nullptr,
                  std::max(50.0f, x1 - x0 - 24));
  };
  const ImU32 red = IM_COL32(255, 120, 110, 255), yellow = IM_COL32(255, 210, 90, 255);
  const auto image = [&](const WindowTexture& t, float u0, float u1) {
    draw->AddImage(textureId(t), ImVec2(p0.x + u0 * (p1.x - p0.x), p0.y), ImVec2(p0.x + u1 * (p1.x - p0.x), p1.y),
                   ImVec2(u0, 0), ImVec2(u1, 1));
  };
  const std::string& error = shown.actual.error;
  const std::string no_reference =
      "No reference image to show." + (shown.expected_note.empty() ? std::string() : "\n" + shown.expected_note);

  switch (state.view()) {
    case View::Yours:
      if (!textures.actual.empty()) image(textures.actual, 0, 1);
      else message(error, red);
      break;
    case View::Reference:
      if (!textures.expected.empty()) image(textures.expected, 0, 1);
      else message(no_reference, yellow);
      break;
    case View::Difference:
      if (!textures.heat.empty()) image(textures.heat, 0, 1);
      else if (textures.actual.empty()) message(error, red);
      else message(no_reference, yellow);
      break;
    case View::Split: {
      const float u = std::round(state.split() * float(w)) / float(w);
      if (!textures.actual.empty()) image(textures.actual, 0, u);
      else message(error, red, 0, u);
      if (!textures.expected.empty()) image(textures.expected, u, 1);
      else message(no_reference, yellow, u, 1);
      const float x = p0.x + u * (p1.x - p0.x);
      draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 255, 255, 200), 1);
      break;
    }
  }
  // The last action's result (saved, screenshot), under the image: the panel's
  // layout stays put.
  if (!state.message().empty())
    draw->AddText(ImVec2(8, area_h - ImGui::GetFontSize() - 6),
                  state.messageIsError() ? IM_COL32(255, 110, 100, 255) : IM_COL32(120, 230, 120, 255),
                  state.message().c_str());
}

void drawBuildOutput(const ViewerState& state, float window_w, float window_h) {
  const float margin = 12;
  ImGui::SetNextWindowPos(ImVec2(margin, margin));
  ImGui::SetNextWindowSize(ImVec2(std::max(100.0f, window_w - kPanelWidth - 2 * margin), window_h - 2 * margin));
  ImGui::SetNextWindowBgAlpha(0.96f);
  ImGui::PushStyleColor(ImGuiCol_TitleBg, ImVec4(0.55f, 0.1f, 0.1f, 1));
  ImGui::PushStyleColor(ImGuiCol_TitleBgActive, ImVec4(0.65f, 0.12f, 0.12f, 1));
  const UncompiledExercise* broken = state.shownSceneUncompiled();
  const std::string title = broken == nullptr ? "Build failed: your code does not compile"
                                              : broken->describe() + ": its exercise runs as stubs";
  ImGui::Begin(title.c_str(), nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PushStyleColor(ImGuiCol_Text, kYellow);
  ImGui::TextWrapped("Fix the first error and save: the viewer rebuilds and re-renders on its own.");
  ImGui::PopStyleColor();
  ImGui::TextColored(kGray, "%s", state.builder() ? state.builder()->setup().describe().c_str() : "");
  ImGui::Separator();
  std::size_t start = 0;
  const std::string& text = state.lastBuild()->output;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const bool error = line.find("error") != std::string::npos;
    const bool warning = line.find("warning") != std::string::npos;
    if (error) ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    else if (warning) ImGui::PushStyleColor(ImGuiCol_Text, kYellow);
    ImGui::TextWrapped("%s", line.c_str());
    if (error || warning) ImGui::PopStyleColor();
    start = end + 1;
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace shadelab::viewer

#include "panel.h"

#include "scene_edit.h"
#include "shadelab/grader/look_hints.h"
#include "shadelab/scene_names.h"
#include "view_images.h"
#include "viewer_style.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdint>

namespace shadelab::viewer {

namespace {

bool colorEdit(const char* label, Color4& c) {
  float v[4] = {c.r, c.g, c.b, c.a};
  if (!ImGui::ColorEdit4(label, v, ImGuiColorEditFlags_Float)) return false;
  c = {v[0], v[1], v[2], v[3]};
  return true;
}

void wrappedIn(const ImVec4& color, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

// Which scene (k/N, id, title) and the arrows to step through them. Returns the
// step asked for (-1, 0, 1), taken once the panel is drawn, so that the rest of
// this frame's panel still shows the scene it began with.
int sceneSection(const ViewerState& state) {
  int step = 0;
  if (ImGui::ArrowButton("##prev", ImGuiDir_Left)) step = -1;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next", ImGuiDir_Right)) step = 1;
  ImGui::SameLine();
  const SceneSlot& s = state.slot();
  ImGui::Text("%zu/%zu  %s", state.current() + 1, state.count(), s.entry.id().c_str());
  if (s.loaded && !s.edited.title.empty()) ImGui::TextWrapped("%s", s.edited.title.c_str());
  if (!s.loaded) ImGui::TextColored(kRed, "%s", s.load_error.c_str());
  return step;
}

// Building, ok or failed (the compiler's messages are in the image area).
void buildSection(const ViewerState& state) {
  const ModuleBuilder* builder = state.builder();
  if (builder == nullptr) return;
  const auto& last = state.lastBuild();
  if (builder->busy()) ImGui::TextColored(kYellow, "building your code... %.1f s", builder->elapsed());
  else if (last && last->complete()) ImGui::TextColored(kGreen, "build ok (%.1f s)", last->seconds);
  else if (last && last->ok) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    for (const UncompiledExercise& u : last->uncompiled)
      ImGui::TextWrapped("%s: its scenes show the error, the rest runs", u.describe().c_str());
    ImGui::PopStyleColor();
  }
  else if (last) ImGui::TextColored(kRed, "BUILD FAILED: the compiler's messages are on the left");
  else ImGui::TextColored(kGray, "watching %s", (state.options().root / "exercises").string().c_str());
}

// Yours or the reference implementation (disabled without one).
void implementationSection(ViewerState& state) {
  ImGui::TextUnformatted("implementation:");
  ImGui::SameLine();
  if (ImGui::RadioButton("yours", !state.showingReference())) state.showReference(false);
  ImGui::SameLine();
  if (!state.hasReference()) ImGui::BeginDisabled();
  if (ImGui::RadioButton("reference (I)", state.showingReference())) state.showReference(true);
  if (!state.hasReference()) ImGui::EndDisabled();
}

// The render's time and what went wrong in it, or why there is no picture.
void renderSection(const ViewerState& state) {
  const Rendered& a = state.shown().actual;
  if (a.image) {
    ImGui::Text("rendered in %.1f ms (%s pipeline)", a.milliseconds, toString(state.slot().edited.pipeline));
    if (a.numeric.any())
      ImGui::TextColored(kRed, "NaN %ld, Inf %ld, negative %ld values in the output (first at %d, %d)",
                         a.numeric.nan, a.numeric.inf, a.numeric.negative, a.numeric.first_x, a.numeric.first_y);
    for (const std::string& e : a.gl_errors) ImGui::TextColored(kYellow, "GL reported %s", e.c_str());
  } else if (!a.error.empty()) {
    wrappedIn(kRed, a.error);
  }
}

// Pass or fail as the grader scores it, and against what.
void scoreSection(const ViewerState& state) {
  const Shown& shown = state.shown();
  const grader::Grading& grading = state.slot().grading;
  if (shown.comparison) {
    const auto& t = grading.tolerance;
    if (shown.comparison->passed) ImGui::TextColored(kGreen, "PASS  %g/%g pt", grading.points, grading.points);
    else ImGui::TextColored(kRed, "FAIL  %.2g/%g pt", shown.comparison->credit * grading.points, grading.points);
    if (shown.comparison->perceptual)  // a look: the perceptual bound's words (docs/grading.md, "Looks")
      ImGui::TextWrapped("%s", shown.comparison->reason.c_str());
    else
      ImGui::TextWrapped("max error %g/255; %.3f%% of the pixels over %d/255 (allowed %.3f%%)",
                         double(shown.comparison->max_error), 100 * shown.comparison->failing_fraction,
                         t.channel_threshold, 100 * t.max_failing_fraction);
    wrappedIn(kGray, "against the " + shown.expected_source);
  } else if (state.expectedPending()) {
    ImGui::TextColored(kGray, "score: updates when the camera stops");
  } else if (!shown.expected_note.empty()) {
    wrappedIn(kGray, "no score: " + shown.expected_note);
  }
}

void frameTimeSection(const ViewerState& state) {
  const double avg = state.timings().averageFrameMs();
  ImGui::Text("frame %.1f ms (%.0f fps), last render %.1f ms", avg, avg > 0 ? 1000 / avg : 0.0,
              state.timings().last_render_ms);
}

// A word of the heatmap's legend in the color of `error`.
void heatLegend(int error, int threshold, const std::string& text) {
  std::uint8_t c[3];
  heatColor(error, threshold, c);
  ImGui::TextColored(ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1), "%s", text.c_str());
}

// Yours, reference, difference (with the heatmap's legend) or split (with its slider).
void viewSection(ViewerState& state) {
  int v = int(state.view());
  ImGui::RadioButton("yours (1)", &v, int(View::Yours));
  ImGui::SameLine();
  ImGui::RadioButton("reference (2)", &v, int(View::Reference));
  ImGui::RadioButton("difference (3)", &v, int(View::Difference));
  ImGui::SameLine();
  ImGui::RadioButton("split (4)", &v, int(View::Split));
  state.setView(View(v));
  if (state.view() == View::Split) ImGui::SliderFloat("split", &state.split(), 0, 1, "%.2f");
  if (state.view() == View::Difference) {
    const SceneSlot& s = state.slot();
    const int threshold = s.loaded ? s.grading.tolerance.channel_threshold : 1;
    heatLegend(threshold, threshold, "blue: within " + std::to_string(threshold) + "/255");
    ImGui::SameLine();
    heatLegend(threshold + 1, threshold, "yellow");
    ImGui::SameLine();
    ImGui::TextUnformatted("to");
    ImGui::SameLine();
    heatLegend(64, threshold, "red (64+)");
  }
}

// The pipeline (those the scene allows) and, for the C++ pipelines, the specular model.
void pipelineSection(ViewerState& state) {
  Scene& e = state.slot().edited;
  const auto allowed = allowedPipelines(e);
  if (ImGui::BeginCombo("pipeline", toString(e.pipeline))) {
    for (Pipeline p : allowed)
      if (ImGui::Selectable(toString(p), p == e.pipeline) && p != e.pipeline) e.pipeline = p, state.markEdited();
    ImGui::EndCombo();
  }
  if (e.lighting && e.pipeline != Pipeline::Gl) {
    int m = int(e.specular_model);
    if (ImGui::Combo("specular", &m, "blinn (n.h)\0phong (r.v)\0")) {
      e.specular_model = ex02::SpecularModel(m);
      state.markEdited();
    }
  }
}

bool materialWidgets(Material& m) {
  bool changed = colorEdit("ambient", m.ambient);
  changed |= colorEdit("diffuse", m.diffuse);
  changed |= colorEdit("specular", m.specular);
  changed |= colorEdit("emission", m.emission);
  changed |= ImGui::SliderFloat("shininess", &m.shininess, 0, 128, "%.1f");
  return changed;
}

// A look (EX2.18): sliders that try a material instead of your lookMaterial,
// the lecture's hints on what is drawn, and the button that writes the tried
// material into your source (docs/viewer.md, "Looks").
void lookWidgets(ViewerState& state, std::size_t index) {
  const Object& obj = state.slot().edited.objects[index];
  const std::string name(scene_names::nameOf(scene_names::kMaterialLooks, *obj.look));
  const auto& drawn = state.shown().actual.looks;
  const auto it = std::find_if(drawn.begin(), drawn.end(), [&](const LookMaterial& l) { return l.look == *obj.look; });
  ImGui::TextWrapped("look %s: %s", name.c_str(),
                     obj.look_trial ? "the material tried here (not yet in your file)" : "your lookMaterial");
  Material m = obj.look_trial ? *obj.look_trial : it != drawn.end() ? it->material : Material{};
  if (materialWidgets(m)) state.tryLook(index, m);
  if (obj.look_trial && ImGui::Button("write into lighting.cpp")) state.writeLook(index);
  if (it != drawn.end())
    for (const std::string& hint : grader::lookHints(*it)) wrappedIn(kYellow, "hint: " + hint);
}

// Each object's material; a scene of one object shows it without a tree node.
void materialsSection(ViewerState& state, PanelState& panel) {
  Scene& e = state.slot().edited;
  if (!e.lighting || !ImGui::CollapsingHeader("Materials", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (std::size_t i = 0; i < e.objects.size(); ++i) {
    Object& obj = e.objects[i];
    ImGui::PushID(int(i));
    // A look's sliders are the practical's tool: shown open.
    const ImGuiTreeNodeFlags open = obj.look ? ImGuiTreeNodeFlags_DefaultOpen : 0;
    if (e.objects.size() == 1 ||
        ImGui::TreeNodeEx("object", open, "object %zu: %s", i, obj.mesh_description.c_str())) {
      if (obj.look) {
        lookWidgets(state, i);
        if (e.objects.size() != 1) ImGui::TreePop();
        ImGui::PopID();
        continue;
      }
      Material& m = obj.material;
      const bool changed = materialWidgets(m);
      if (i == 0) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        panel.shininess_widget[0] = a.x, panel.shininess_widget[1] = a.y;
        panel.shininess_widget[2] = b.x - a.x, panel.shininess_widget[3] = b.y - a.y;
      }
      if (changed) state.markEdited();
      if (e.objects.size() != 1) ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

// One light's colors, position or direction, spot cone and attenuation; true when changed.
bool lightWidgets(Light& l) {
  bool changed = colorEdit("ambient", l.ambient);
  changed |= colorEdit("diffuse", l.diffuse);
  changed |= colorEdit("specular", l.specular);
  bool directional = l.position.w == 0;
  if (ImGui::Checkbox("directional (w = 0)", &directional)) {
    l.position.w = directional ? 0.0f : 1.0f;
    if (directional) l.spot_cutoff = 180;
    changed = true;
  }
  changed |= ImGui::DragFloat3(directional ? "direction" : "position", &l.position.x, 0.05f);
  if (directional) return changed;
  bool spot = l.spot_cutoff != 180;
  if (ImGui::Checkbox("spotlight", &spot)) {
    l.spot_cutoff = spot ? 30.0f : 180.0f;
    changed = true;
  }
  if (spot) {
    changed |= ImGui::SliderFloat("cutoff", &l.spot_cutoff, 0, 90, "%.1f deg");
    changed |= ImGui::SliderFloat("exponent", &l.spot_exponent, 0, 128, "%.1f");
    changed |= ImGui::DragFloat3("spot direction", &l.spot_direction.x, 0.02f);
  }
  float k[3] = {l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation};
  if (ImGui::DragFloat3("attenuation", k, 0.01f, 0, 100, "%.3f")) {
    l.constant_attenuation = std::max(0.0f, k[0]);
    l.linear_attenuation = std::max(0.0f, k[1]);
    l.quadratic_attenuation = std::max(0.0f, k[2]);
    changed = true;
  }
  return changed;
}

// Every light, then the light model (global ambient, local viewer, two-sided).
void lightsSection(ViewerState& state) {
  Scene& e = state.slot().edited;
  if (!e.lighting || !ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (std::size_t i = 0; i < e.lights.size(); ++i) {
    Light& l = e.lights[i];
    ImGui::PushID(1000 + int(i));
    const char* kind = l.position.w == 0 ? "directional" : l.spot_cutoff != 180 ? "spot" : "point";
    if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "GL_LIGHT%zu (%s)", i, kind)) {
      if (lightWidgets(l)) state.markEdited();
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  bool changed = colorEdit("global ambient", e.light_model.ambient);
  changed |= ImGui::Checkbox("local viewer", &e.light_model.local_viewer);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("two-sided", &e.light_model.two_side);
  if (changed) state.markEdited();
}

// Reset the camera or every edit; save the edited scene as a scene file.
void resetAndSaveSection(ViewerState& state, PanelState& panel) {
  if (ImGui::Button("reset camera (R)")) state.resetCamera();
  ImGui::SameLine();
  if (ImGui::Button("reset edits")) state.resetEdits();
  const SceneSlot& s = state.slot();
  if (panel.save_path.empty() || panel.save_for != s.entry.id()) {
    panel.save_path = s.entry.name + "_edited.json";
    panel.save_for = s.entry.id();
  }
  ImGui::SetNextItemWidth(kPanelWidth - 150);
  ImGui::InputText("##save", &panel.save_path);
  ImGui::SameLine();
  if (ImGui::Button("save as JSON")) state.saveEdited(panel.save_path);
}

// What the framework called while rendering the scene with the student's module.
void callsSection(const ViewerState& state) {
  if (!state.slot().loaded || !ImGui::CollapsingHeader("Functions this scene calls")) return;
  const auto& calls = state.shown().actual.calls;
  if (calls.empty()) ImGui::TextUnformatted("(known once your code has rendered it)");
  for (const std::string& f : calls) ImGui::BulletText("%s", f.c_str());
}

void keysSection() {
  if (!ImGui::CollapsingHeader("Keys and mouse")) return;
  ImGui::TextUnformatted(
      "left drag      orbit          wheel       zoom\n"
      "right drag     pan (or shift + left drag)\n"
      "left / right   previous / next scene (also P / N)\n"
      "1 2 3 4        yours / reference / difference / split\n"
      "               (drag the split line in the split view)\n"
      "I              your implementation / the reference\n"
      "R              reset the camera\n"
      "B              rebuild now      S or F12  screenshot\n"
      "Q or Esc       quit");
}

}  // namespace

void drawPanel(ViewerState& state, PanelState& panel, float window_width, float window_height) {
  ImGui::SetNextWindowPos(ImVec2(window_width - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, window_height));
  ImGui::Begin("shadelab view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const int scene_step = sceneSection(state);
  ImGui::Separator();
  buildSection(state);
  implementationSection(state);
  renderSection(state);
  scoreSection(state);
  frameTimeSection(state);
  ImGui::Separator();
  viewSection(state);
  if (state.slot().loaded) {
    ImGui::Separator();
    pipelineSection(state);
    materialsSection(state, panel);
    lightsSection(state);
    ImGui::Separator();
    resetAndSaveSection(state, panel);
  }
  callsSection(state);
  keysSection();
  ImGui::End();
  if (scene_step > 0) state.nextScene();
  if (scene_step < 0) state.previousScene();
}

}  // namespace shadelab::viewer

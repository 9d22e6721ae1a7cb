// The window: GLFW, ImGui and the textures of what the ViewerState shows; input
// becomes the state's calls. The panel is panel.cpp, the image area
// image_area.cpp, the scripted mode scripted.cpp.
#include "viewer.h"

#include "image_area.h"
#include "imgui_renderer.h"
#include "panel.h"
#include "scene_edit.h"
#include "shadelab/scene_writer.h"
#include "scripted.h"
#include "view_images.h"
#include "viewer_state.h"
#include "viewer_style.h"
#include "window_gl.h"

#include "shadelab/gl_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace shadelab::viewer {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string glfwLastError;
void onGlfwError(int code, const char* text) { glfwLastError = std::to_string(code) + ": " + text; }

void* glfwLookup(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options) : o_(options), state_(options), script_(o_) {}
  ~Viewer();
  int run();

 private:
  void openWindow();
  void renderIfNeeded();
  void uploadTextures();
  void uploadHeatmap();
  void handleInput();
  void handleMouse(SceneSlot& slot);
  void handleKeys();
  void takeScreenshot(const fs::path& file);
  fs::path nextScreenshotName() const;
  nlohmann::json status() const;
  std::pair<float, float> windowSize() const;

  ViewerOptions o_;
  ViewerState state_;
  ScriptedRun script_;
  PanelState panel_;

  GLFWwindow* window_ = nullptr;
  WindowGl gl_;
  std::unique_ptr<ImGuiRenderer> imgui_renderer_;
  bool imgui_glfw_ = false;
  ShownTextures textures_;
  bool textures_stale_ = true, heat_stale_ = true;
  std::string title_;  // the scene the window's title names

  // input
  enum class Drag { None, Orbit, Pan, Split };
  Drag drag_ = Drag::None;
  std::vector<int> pressed_keys_;  // filled by the GLFW key callback
  ImageRect image_;                // where the render is drawn
  long clicks_ = 0;                // left clicks seen, and where the last was
  ImVec2 last_click_{0, 0};
};

Viewer::~Viewer() {
  if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
    textures_.actual.destroy(gl_);
    textures_.expected.destroy(gl_);
    textures_.heat.destroy(gl_);
    imgui_renderer_.reset();
    if (imgui_glfw_) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
  }
  glfwTerminate();
}

std::pair<float, float> Viewer::windowSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {float(w), float(h)};
}

void Viewer::openWindow() {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    throw std::runtime_error("cannot start GLFW (" + glfwLastError +
                             "). Is there a display? Set DISPLAY, or run under a virtual one: xvfb-run -a "
                             "build/shadelab-view ...");
  const SceneSlot& first = state_.slotAt(0);
  const int max_w = first.loaded ? first.edited.width : 256;
  const int max_h = first.loaded ? first.edited.height : 256;
  const int area_w = std::max(512, max_w), area_h = std::max(600, max_h);
  const int width = o_.window_width > 0 ? o_.window_width : area_w + int(kPanelWidth);
  const int height = o_.window_height > 0 ? o_.window_height : area_h;
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, "shadelab view", nullptr, nullptr);
  if (window_ == nullptr)
    throw std::runtime_error("cannot open a window with a GL context (" + glfwLastError + ")");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(o_.screenshot.empty() && o_.spin_degrees == 0 ? 1 : 0);
  gl_.load(glfwLookup);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the student's folder
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  // Before ImGui's backend installs its callbacks: it chains to this one.
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_PRESS) static_cast<Viewer*>(glfwGetWindowUserPointer(window))->pressed_keys_.push_back(key);
  });
  imgui_glfw_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
  imgui_renderer_ = std::make_unique<ImGuiRenderer>(gl_);
}

void Viewer::renderIfNeeded() {
  if (!state_.pendingRender()) return;
  const std::string& id = state_.slot().entry.id();
  if (title_ != id) {
    title_ = id;
    glfwSetWindowTitle(window_, ("shadelab view - " + title_).c_str());
  }
  const bool camera_moving = drag_ == Drag::Orbit || drag_ == Drag::Pan || o_.spin_degrees != 0;
  glfwMakeContextCurrent(nullptr);  // the headless context cannot be made current over the window's
  state_.render(camera_moving);
  glfwMakeContextCurrent(window_);
  textures_stale_ = true;
}

void Viewer::uploadTextures() {
  if (!textures_stale_) return;
  textures_stale_ = false;
  const Shown& shown = state_.shown();
  if (shown.actual.image) {
    const Rgba8 a = toRgba8(*shown.actual.image);
    textures_.actual.upload(gl_, a.width, a.height, a.pixels.data());
  } else {
    textures_.actual.destroy(gl_);
  }
  if (shown.expected) {
    const Rgba8 e = toRgba8(*shown.expected);
    textures_.expected.upload(gl_, e.width, e.height, e.pixels.data());
  } else {
    textures_.expected.destroy(gl_);
  }
  heat_stale_ = true;
}

// The heatmap only when the difference view shows it.
void Viewer::uploadHeatmap() {
  if (!heat_stale_ || state_.view() != View::Difference) return;
  heat_stale_ = false;
  const Shown& shown = state_.shown();
  if (shown.actual.image && shown.expected) {
    const Rgba8 h =
        errorHeatmap(*shown.actual.image, *shown.expected, state_.slot().grading.tolerance.channel_threshold);
    textures_.heat.upload(gl_, h.width, h.height, h.pixels.data());
  } else {
    textures_.heat.destroy(gl_);
  }
}

fs::path Viewer::nextScreenshotName() const {
  const SceneSlot& s = state_.slot();
  for (int n = 1;; ++n) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "-%03d.png", n);
    fs::path p = o_.screenshot_dir / ("shadelab-view-" + s.entry.exercise + "-" + s.entry.name + suffix);
    if (!fs::exists(p)) return p;
  }
}

// Orbit, pan, zoom and the split line's drag, over the image.
void Viewer::handleMouse(SceneSlot& s) {
  ImGuiIO& io = ImGui::GetIO();
  const int w = s.loaded ? s.edited.width : 256, h = s.loaded ? s.edited.height : 256;
  const float x0 = image_.x, y0 = image_.y, x1 = x0 + float(w) * image_.scale, y1 = y0 + float(h) * image_.scale;
  const ImVec2 mouse = io.MousePos;
  const bool over_image = mouse.x >= x0 && mouse.x < x1 && mouse.y >= y0 && mouse.y < y1;
  const float split_x = x0 + std::round(state_.split() * float(w)) * image_.scale;

  if (!io.WantCaptureMouse && s.loaded) {
    if (drag_ == Drag::None && (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)) &&
        over_image) {
      if (state_.view() == View::Split && ImGui::IsMouseClicked(0) && std::abs(mouse.x - split_x) < 6)
        drag_ = Drag::Split;
      else if (ImGui::IsMouseClicked(0) && !io.KeyShift) drag_ = Drag::Orbit;
      else drag_ = Drag::Pan;
    }
    if (over_image && io.MouseWheel != 0) {
      zoomCamera(s.edited.camera, std::pow(0.9f, io.MouseWheel));
      state_.markCameraMoved();
    }
  }
  if (drag_ != Drag::None) {
    const bool held = ImGui::IsMouseDown(0) || ImGui::IsMouseDown(1) || ImGui::IsMouseDown(2);
    const ImVec2 d = io.MouseDelta;
    if (!held) {
      drag_ = Drag::None;
      state_.cameraReleased();
    } else if (d.x != 0 || d.y != 0) {
      if (drag_ == Drag::Orbit) {
        orbitCamera(s.edited.camera, -0.4f * d.x, -0.4f * d.y);
        state_.markCameraMoved();
      } else if (drag_ == Drag::Pan) {
        panCamera(s.edited.camera, d.x / image_.scale, d.y / image_.scale, w, h);
        state_.markCameraMoved();
      } else if (drag_ == Drag::Split) {
        state_.split() = std::clamp((mouse.x - x0) / (float(w) * image_.scale), 0.0f, 1.0f);
      }
    }
  }
  if (ImGui::IsMouseClicked(0)) {
    ++clicks_;
    last_click_ = io.MousePos;
  }
}

// Keys pressed since the last frame, even if already released (a quick tap
// during a slow render would be lost in ImGui's key-down state).
void Viewer::handleKeys() {
  std::vector<int> keys;
  keys.swap(pressed_keys_);
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  const auto pressed = [&](int key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); };
  if (pressed(GLFW_KEY_RIGHT) || pressed(GLFW_KEY_PAGE_DOWN) || pressed(GLFW_KEY_N)) {
    state_.nextScene();
    drag_ = Drag::None;
  }
  if (pressed(GLFW_KEY_LEFT) || pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_P)) {
    state_.previousScene();
    drag_ = Drag::None;
  }
  if (pressed(GLFW_KEY_1)) state_.setView(View::Yours);
  if (pressed(GLFW_KEY_2)) state_.setView(View::Reference);
  if (pressed(GLFW_KEY_3)) state_.setView(View::Difference);
  if (pressed(GLFW_KEY_4)) state_.setView(View::Split);
  if (pressed(GLFW_KEY_V)) state_.setView(View((int(state_.view()) + 1) % 4));
  if (pressed(GLFW_KEY_I) && state_.hasReference()) state_.showReference(!state_.showingReference());
  if (pressed(GLFW_KEY_R)) state_.resetCamera();
  if (pressed(GLFW_KEY_B)) state_.requestBuild();
  if (pressed(GLFW_KEY_S) || pressed(GLFW_KEY_F12)) takeScreenshot(nextScreenshotName());
  if (pressed(GLFW_KEY_Q) || pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Viewer::handleInput() {
  handleMouse(state_.slot());
  handleKeys();
}

void Viewer::takeScreenshot(const fs::path& file) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<unsigned char> rgba(std::size_t(w) * h * 4);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glReadBuffer(GL_BACK);
  gl_.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &rgba[(std::size_t(h - 1 - y) * w + x) * 4];
      image.set(x, y, Color4(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f));
    }
  try {
    writeImage(file, image);
    state_.setMessage("screenshot " + fs::absolute(file).string(), false);
    std::cout << "wrote " << file.string() << " (window " << w << "x" << h << "; the scene's image at "
              << image_.x << "," << image_.y << ", zoom " << image_.scale << ")" << std::endl;
  } catch (const std::exception& e) {
    state_.setMessage(e.what(), true);
    std::cerr << "shadelab-view: " << e.what() << "\n";
  }
}

// The state's status, and what only the window knows.
nlohmann::json Viewer::status() const {
  nlohmann::json out = state_.status();
  const auto [w, h] = windowSize();
  out["window"] = {{"width", int(w)}, {"height", int(h)}};
  const SceneSlot& s = state_.slot();
  out["image_rect"] = {{"x", image_.x},
                       {"y", image_.y},
                       {"scale", image_.scale},
                       {"width", s.loaded ? s.edited.width : 0},
                       {"height", s.loaded ? s.edited.height : 0}};
  out["clicks"] = {{"count", clicks_}, {"x", last_click_.x}, {"y", last_click_.y}};
  const float* r = panel_.shininess_widget;
  out["widgets"] = {{"shininess", {{"x", r[0]}, {"y", r[1]}, {"width", r[2]}, {"height", r[3]}}}};
  return out;
}

int Viewer::run() {
  if (!state_.findScenes(std::cerr)) return 2;
  // The first scene now (its size sizes the window, a bad --set is a usage error);
  // the others when they are shown.
  SceneSlot& first = state_.slotAt(0);
  if (!state_.loadSlot(first) && !o_.settings.empty() && first.load_error.rfind("--set", 0) == 0) {
    std::cerr << "shadelab-view: " << first.load_error << "\n";
    return 2;
  }
  if (!o_.save.empty()) {
    if (!first.loaded) {
      std::cerr << "shadelab-view: " << first.load_error << "\n";
      return 2;
    }
    try {
      saveScene(first.edited, o_.save);
      std::cout << "saved " << o_.save.string() << "\n";
    } catch (const std::exception& e) {
      std::cerr << "shadelab-view: " << e.what() << "\n";
      return 2;
    }
  }
  try {
    preloadGlLibrary();  // before any module: their gl* bind to it
    openWindow();
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: " << e.what() << "\n";
    return 1;
  }
  state_.loadReferenceImplementation();
  state_.startStudentImplementation();
  if (o_.show_reference_implementation && !state_.hasReference())
    std::cerr << "shadelab-view: no reference implementation (" << (o_.build_dir / "modules").string()
              << "/shadelab_solutions.so); showing yours\n";

  StatusFile status_file(o_.status_file);
  const auto screenshot = [this](const fs::path& file) { takeScreenshot(file); };
  int exit_code = 0;
  bool wait = false;
  while (!glfwWindowShouldClose(window_)) {
    if (script_.active() || !wait) glfwPollEvents();
    else glfwWaitEventsTimeout(0.25);
    const auto frame_start = Clock::now();
    state_.beginFrame();

    state_.pollBuild();
    if (o_.spin_degrees != 0 && state_.slot().loaded) {
      orbitCamera(state_.slot().edited.camera, o_.spin_degrees, 0);
      state_.markCameraMoved();
    }
    const bool rendered = state_.pendingRender();
    renderIfNeeded();
    state_.endRenderStep();
    uploadTextures();
    uploadHeatmap();

    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const auto [win_w, win_h] = windowSize();
    const SceneSlot& s = state_.slot();
    image_ = imageRectFor(s.loaded ? s.edited.width : 256, s.loaded ? s.edited.height : 256,
                          std::max(1.0f, win_w - kPanelWidth), win_h, o_.scale);
    drawImageArea(state_, textures_, image_, win_h);
    if (state_.showBuildOutput()) drawBuildOutput(state_, win_w, win_h);
    drawPanel(state_, panel_, win_w, win_h);
    handleInput();
    ImGui::Render();
    gl_.glViewport(0, 0, int(win_w), int(win_h));
    gl_.glClearColor(0.11f, 0.11f, 0.13f, 1);
    gl_.glClear(GL_COLOR_BUFFER_BIT);
    imgui_renderer_->render(ImGui::GetDrawData());

    const ScriptedRun::Step step = script_.afterFrame(state_, state_.settled(), screenshot);
    if (step == ScriptedRun::Step::BadEdit) {
      exit_code = 2;
      break;
    }
    const bool done = step == ScriptedRun::Step::Finished;
    status_file.write(status(), done);
    glfwSwapBuffers(window_);

    state_.timings().addFrame(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count(),
                              rendered);
    if (done) break;
    if (script_.pastTimeout()) {
      std::cerr << "shadelab-view: gave up after " << script_.timeout() << " s: the viewer did not become idle"
                << (o_.wait_build_ok ? " with a build that compiles" : "") << "\n";
      exit_code = 3;
      break;
    }
    // Idle (nothing to render, no build running, no drag): wait for events.
    wait = !state_.pendingRender() && drag_ == Drag::None && !state_.buildBusy() && !ImGui::IsAnyItemActive();
  }
  if (!o_.frame_stats.empty()) writeFrameStats(o_.frame_stats, state_);
  return exit_code;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace shadelab::viewer

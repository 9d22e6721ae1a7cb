#include "viewer.h"

#include "imgui_renderer.h"
#include "module_builder.h"
#include "scene_edit.h"
#include "scene_writer.h"
#include "view_images.h"
#include "window_gl.h"

#include "shadelab/atomic_file.h"
#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"
#include "shadelab/implementation.h"
#include "shadelab/render.h"
#include "shadelab/student_error.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace shadelab::viewer {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr float kPanelWidth = 400;
const ImVec4 kRed(1.0f, 0.42f, 0.38f, 1), kGreen(0.45f, 0.9f, 0.45f, 1), kYellow(1, 0.85f, 0.3f, 1),
    kGray(0.65f, 0.65f, 0.65f, 1);

std::string glfwLastError;
void onGlfwError(int code, const char* text) { glfwLastError = std::to_string(code) + ": " + text; }

void* glfwLookup(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

const char* viewName(View v) {
  switch (v) {
    case View::Yours: return "yours";
    case View::Reference: return "reference";
    case View::Difference: return "difference";
    case View::Split: return "split";
  }
  return "?";
}

// The folder above scenes/ holds refs/ (catalogue.cpp's layout).
grader::SceneEntry entryForFile(const fs::path& file) {
  grader::SceneEntry e;
  e.file = fs::absolute(file);
  const fs::path folder = e.file.parent_path();
  const fs::path exercise = folder.filename() == "scenes" ? folder.parent_path() : folder;
  e.exercise = exercise.filename().string();
  e.name = e.file.stem().string();
  e.reference = exercise / "refs" / (e.name + ".png");
  return e;
}

struct SceneSlot {
  grader::SceneEntry entry;
  bool loaded = false;
  std::string load_error;
  Scene original, edited;
  bool params_edited = false;
  bool reference_read = false;
  std::optional<Image> stored_reference;
  std::string stored_reference_error;

  bool modified() const {
    return params_edited || !sameCamera(original.camera, edited.camera) || original.width != edited.width ||
           original.height != edited.height || original.pipeline != edited.pipeline;
  }
};

SceneSlot slotFor(grader::SceneEntry entry) {
  SceneSlot s;
  s.entry = std::move(entry);
  return s;
}

// One render with one implementation, student code's failures caught.
struct Rendered {
  std::optional<Image> image;
  std::string error;  // why there is no image
  double milliseconds = 0;
  std::string renderer;
  std::vector<std::string> gl_errors;
  NumericIssues numeric;
  std::vector<std::string> calls;  // what the framework called (the student's module records them)
};

Rendered renderWith(const Scene& scene, const Implementation& impl) {
  Rendered out;
  try {
    RenderResult r = renderScene(scene, impl);
    out.image = std::move(r.image);
    out.milliseconds = r.milliseconds;
    out.renderer = r.gl.renderer;
    out.gl_errors = std::move(r.gl_errors);
    out.numeric = r.numeric;
  } catch (const NotImplemented& e) {
    out.error = e.function() + " is not implemented yet (it still throws NotImplemented)";
  } catch (const StudentError& e) {
    out.error = std::string("your code broke its contract: ") + e.what();
  } catch (const GlError& e) {
    out.error = std::string("GL: ") + e.what();
  } catch (const std::exception& e) {
    out.error = std::string("exception while rendering: ") + e.what();
  } catch (...) {
    out.error = "the code threw something that is not a std::exception";
  }
  out.calls = Implementation::takeCalls();
  return out;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options) : o_(options), view_(options.view), split_(options.split) {}
  ~Viewer();
  int run();

 private:
  // set-up
  bool findScenes();
  bool loadSlot(SceneSlot& slot);
  void openWindow();
  void loadReferenceImplementation();
  void startStudentImplementation();
  void loadStudentModule(const fs::path& module);

  // per frame
  void pollBuild();
  void renderIfNeeded();
  void uploadTextures();
  void uploadHeatmap();
  void handleInput();
  void drawImageArea();
  void drawPanel();
  void drawBuildError();
  void takeScreenshot(const fs::path& file);
  void writeStatus(bool force);
  nlohmann::json status() const;
  void selectScene(std::size_t index);
  void markEdited() {
    slot().params_edited = true, dirty_actual_ = dirty_expected_ = true;
    edited_frame_ = frame_;
  }
  void markCameraMoved() { dirty_actual_ = dirty_expected_ = true; }
  SceneSlot& slot() { return slots_[current_]; }
  const SceneSlot& slot() const { return slots_[current_]; }
  const Implementation* shownImplementation() const {
    return show_reference_impl_ && reference_ ? reference_.get() : student_;
  }
  bool settled() const;
  fs::path nextScreenshotName() const;

  ViewerOptions o_;
  std::vector<SceneSlot> slots_;
  std::size_t current_ = 0;

  GLFWwindow* window_ = nullptr;
  WindowGl gl_;
  std::unique_ptr<ImGuiRenderer> imgui_renderer_;
  bool imgui_glfw_ = false;
  WindowTexture actual_tex_, expected_tex_, heat_tex_;

  // implementations
  std::vector<std::unique_ptr<Implementation>> student_modules_;  // every one loaded stays mapped
  const Implementation* student_ = nullptr;
  std::string student_error_;  // why there is no student module
  std::unique_ptr<Implementation> reference_;
  bool show_reference_impl_ = false;
  std::unique_ptr<ModuleBuilder> builder_;
  std::unique_ptr<SourceWatcher> watcher_;
  Clock::time_point last_watch_ = Clock::now();
  std::optional<BuildResult> last_build_;
  bool build_started_ = false;
  fs::path module_copies_;
  int module_copy_count_ = 0;

  // what is shown
  bool dirty_actual_ = true, dirty_expected_ = true;
  Rendered actual_;
  std::optional<Image> expected_;
  std::string expected_source_, expected_note_;
  std::optional<grader::Comparison> comparison_;
  bool textures_stale_ = true, heat_stale_ = true;
  View view_;
  float split_;
  std::string message_;  // the last action's result (saved, screenshot ...)
  bool message_is_error_ = false;
  std::string save_path_;
  std::string title_;  // the scene the window's title names
  std::string save_for_;  // the scene save_path_ was made for

  // input
  enum class Drag { None, Orbit, Pan, Split };
  Drag drag_ = Drag::None;
  std::vector<int> pressed_keys_;  // filled by the GLFW key callback
  float image_x_ = 0, image_y_ = 0, image_scale_ = 1;  // where the render is drawn

  // timing
  std::deque<double> frame_ms_;
  std::vector<double> all_frame_ms_, all_render_ms_;
  std::vector<double> all_scene_ms_;  // renderScene's own time: drawing, shading, read-back
  double last_render_ms_ = 0;
  int frames_after_edit_ = -1;  // frames drawn since a scripted --then-set edit
  long frame_ = 0, rendered_frame_ = -1, edited_frame_ = -1;  // for the status file
  long clicks_ = 0;                                           // left clicks seen, and where the last was
  ImVec2 last_click_{0, 0};
  float shininess_widget_[4] = {0, 0, 0, 0};                 // the first shininess slider: x, y, w, h
  std::string last_status_;
  Clock::time_point started_ = Clock::now();
};

Viewer::~Viewer() {
  if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
    actual_tex_.destroy(gl_);
    expected_tex_.destroy(gl_);
    heat_tex_.destroy(gl_);
    imgui_renderer_.reset();
    if (imgui_glfw_) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
  }
  glfwTerminate();
  if (!module_copies_.empty()) {
    std::error_code error;
    fs::remove_all(module_copies_, error);
  }
}

bool Viewer::findScenes() {
  if (o_.scenes.empty()) {
    for (auto& e : grader::discoverScenes(o_.root, o_.held_out)) slots_.push_back(slotFor(std::move(e)));
  } else {
    const auto public_entries = grader::discoverScenes(o_.root, o_.held_out);
    const auto all_entries = grader::discoverScenes(o_.root, true);
    for (const std::string& arg : o_.scenes) {
      std::error_code error;
      if (fs::is_regular_file(arg, error)) {
        slots_.push_back(slotFor(entryForFile(arg)));
        continue;
      }
      auto matches = grader::filterScenes(public_entries, {arg});
      if (matches.empty()) matches = grader::filterScenes(all_entries, {arg});
      if (matches.empty()) {
        std::cerr << "shadelab-view: " << arg
                  << ": no such scene file, id, name or pattern under " << o_.root.string()
                  << " (`shadelab list` shows the scenes)\n";
        return false;
      }
      for (auto& e : matches) slots_.push_back(slotFor(std::move(e)));
    }
  }
  if (slots_.empty()) {
    std::cerr << "shadelab-view: no scenes under " << (o_.root / "exercises").string() << "\n";
    return false;
  }
  return true;
}

bool Viewer::loadSlot(SceneSlot& s) {
  if (s.loaded || !s.load_error.empty()) return s.loaded;
  try {
    s.original = loadScene(s.entry.file);
    s.edited = s.original;
    for (const std::string& setting : o_.settings) applySetting(s.edited, setting);
    s.params_edited = !o_.settings.empty();
    s.loaded = true;
  } catch (const std::exception& e) {
    s.load_error = e.what();
  }
  return s.loaded;
}

void Viewer::openWindow() {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    throw std::runtime_error("cannot start GLFW (" + glfwLastError +
                             "). Is there a display? Set DISPLAY, or run under a virtual one: xvfb-run -a "
                             "build/shadelab-view ...");
  const int max_w = slots_[0].loaded ? slots_[0].edited.width : 256;
  const int max_h = slots_[0].loaded ? slots_[0].edited.height : 256;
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

void Viewer::loadReferenceImplementation() {
  const fs::path module = resolveImplementation("solutions", o_.build_dir / "modules");
  if (!fs::exists(module)) return;  // a student kit has none
  try {
    reference_ = Implementation::load(module);
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: the reference implementation is not usable: " << e.what() << "\n";
  }
}

void Viewer::loadStudentModule(const fs::path& module) {
  // dlopen caches by path: a rebuilt module is loaded from a fresh copy.
  try {
    if (module_copies_.empty()) {
      module_copies_ = fs::temp_directory_path() / ("shadelab-view-" + std::to_string(getpid()));
      fs::create_directories(module_copies_);
    }
    const fs::path copy = module_copies_ / ("module-" + std::to_string(++module_copy_count_) + ".so");
    fs::copy_file(module, copy, fs::copy_options::overwrite_existing);
    auto impl = Implementation::load(copy);
    impl->recordCalls();  // the panel lists what a scene really called
    std::error_code error;
    fs::remove(copy, error);  // stays mapped
    student_ = impl.get();
    student_modules_.push_back(std::move(impl));
    student_error_.clear();
  } catch (const std::exception& e) {
    student_error_ = std::string("cannot load the module: ") + e.what();
  }
  dirty_actual_ = true;
}

void Viewer::startStudentImplementation() {
  if (o_.implementation != "exercises") {
    loadStudentModule(resolveImplementation(o_.implementation, o_.build_dir / "modules"));
    return;
  }
  BuildSetup setup = buildSetupFor(o_.root, o_.build_dir);
  watcher_ = std::make_unique<SourceWatcher>(o_.root);
  bool build_now = setup.kind == BuildSetup::Kind::Direct || o_.rebuild;
  std::error_code error;
  if (setup.kind == BuildSetup::Kind::CMake) {
    if (!fs::exists(setup.module, error) || fs::last_write_time(setup.module, error) < watcher_->newest())
      build_now = true;
    else if (!build_now)
      loadStudentModule(setup.module);
  }
  builder_ = std::make_unique<ModuleBuilder>(std::move(setup));
  if (build_now) {
    builder_->request();
    build_started_ = true;
  }
  if (!o_.watch) watcher_.reset();
}

void Viewer::pollBuild() {
  if (!builder_) return;
  if (watcher_ && secondsSince(last_watch_) > 0.25) {
    last_watch_ = Clock::now();
    if (watcher_->changed()) {
      builder_->request();
      build_started_ = true;
    }
  }
  if (auto result = builder_->take()) {
    last_build_ = std::move(result);
    if (last_build_->ok) {
      loadStudentModule(last_build_->module);
      if (!student_error_.empty()) {
        last_build_->ok = false;
        last_build_->output += "\n" + student_error_ + "\n";
      }
    }
    dirty_actual_ = true;
  }
}

bool Viewer::settled() const {
  if (builder_ && (builder_->busy() || (build_started_ && !last_build_))) return false;
  if (o_.wait_build_ok && builder_ && !(last_build_ && last_build_->ok)) return false;
  if (o_.spin_degrees != 0) return true;
  return !dirty_actual_ && !dirty_expected_;
}

void Viewer::selectScene(std::size_t index) {
  if (slots_.empty()) return;
  current_ = index % slots_.size();
  dirty_actual_ = dirty_expected_ = true;
  drag_ = Drag::None;
}

void Viewer::renderIfNeeded() {
  SceneSlot& s = slot();
  if (!dirty_actual_ && !dirty_expected_) return;
  const auto start = Clock::now();
  if (title_ != s.entry.id()) {
    title_ = s.entry.id();
    glfwSetWindowTitle(window_, ("shadelab view - " + title_).c_str());
  }
  if (!loadSlot(s)) {
    actual_ = {};
    actual_.error = s.load_error;
    expected_.reset();
    comparison_.reset();
    dirty_actual_ = dirty_expected_ = false;
    textures_stale_ = true;
    return;
  }
  // While the camera moves, the reference's live render waits for the drag to end
  // unless the view shows it.
  const bool interacting = drag_ == Drag::Orbit || drag_ == Drag::Pan || o_.spin_degrees != 0;
  const bool defer_expected = interacting && view_ == View::Yours && s.modified();

  glfwMakeContextCurrent(nullptr);  // the headless context cannot be made current over the window's
  if (dirty_actual_) {
    const Implementation* impl = shownImplementation();
    if (impl != nullptr) {
      actual_ = renderWith(s.edited, *impl);
      if (actual_.image) all_scene_ms_.push_back(actual_.milliseconds);
    } else {
      actual_ = {};
      actual_.error = !student_error_.empty() ? student_error_
                      : builder_ && builder_->busy() ? "building your code..."
                      : last_build_ && !last_build_->ok ? "your code does not compile (see the build output)"
                                                         : "no implementation module loaded";
    }
    dirty_actual_ = false;
  }
  if (dirty_expected_ && !defer_expected) {
    expected_.reset();
    expected_note_.clear();
    if (!s.modified()) {
      if (!s.reference_read) {
        s.reference_read = true;
        try {
          if (fs::exists(s.entry.reference)) s.stored_reference = readImage(s.entry.reference);
          else s.stored_reference_error = "no reference image " + s.entry.reference.string();
        } catch (const std::exception& e) {
          s.stored_reference_error = e.what();
        }
      }
      if (s.stored_reference) {
        expected_ = s.stored_reference;
        expected_source_ = "stored reference " + s.entry.reference.filename().string();
      } else {
        expected_source_.clear();
        expected_note_ = s.stored_reference_error;
      }
    }
    if (!expected_ && reference_ && (s.modified() || !s.stored_reference)) {
      Rendered r = renderWith(s.edited, *reference_);
      if (r.image) {
        expected_ = std::move(r.image);
        expected_source_ = "reference implementation, rendered live";
      } else {
        expected_note_ = "the reference implementation failed: " + r.error;
      }
    } else if (!expected_ && s.modified()) {
      expected_source_.clear();
      expected_note_ = "the scene is edited and there is no reference implementation to render it";
    }
    dirty_expected_ = false;
  }
  glfwMakeContextCurrent(window_);

  comparison_.reset();
  if (actual_.image && expected_ && !dirty_expected_)
    comparison_ = grader::compareImages(*actual_.image, *expected_, s.edited.grading.tolerance);
  textures_stale_ = true;
  last_render_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  all_render_ms_.push_back(last_render_ms_);
  rendered_frame_ = frame_;
}

void Viewer::uploadTextures() {
  if (!textures_stale_) return;
  textures_stale_ = false;
  if (actual_.image) {
    const Rgba8 a = toRgba8(*actual_.image);
    actual_tex_.upload(gl_, a.width, a.height, a.pixels.data());
  } else {
    actual_tex_.destroy(gl_);
  }
  if (expected_) {
    const Rgba8 e = toRgba8(*expected_);
    expected_tex_.upload(gl_, e.width, e.height, e.pixels.data());
  } else {
    expected_tex_.destroy(gl_);
  }
  heat_stale_ = true;
}

// The heatmap only when the difference view shows it.
void Viewer::uploadHeatmap() {
  if (!heat_stale_ || view_ != View::Difference) return;
  heat_stale_ = false;
  if (actual_.image && expected_) {
    const Rgba8 h = errorHeatmap(*actual_.image, *expected_, slot().edited.grading.tolerance.channel_threshold);
    heat_tex_.upload(gl_, h.width, h.height, h.pixels.data());
  } else {
    heat_tex_.destroy(gl_);
  }
}

fs::path Viewer::nextScreenshotName() const {
  const SceneSlot& s = slot();
  for (int n = 1;; ++n) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "-%03d.png", n);
    fs::path p = o_.screenshot_dir / ("shadelab-view-" + s.entry.exercise + "-" + s.entry.name + suffix);
    if (!fs::exists(p)) return p;
  }
}

void Viewer::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  SceneSlot& s = slot();
  const int w = s.loaded ? s.edited.width : 256, h = s.loaded ? s.edited.height : 256;
  const float x0 = image_x_, y0 = image_y_, x1 = x0 + float(w) * image_scale_, y1 = y0 + float(h) * image_scale_;
  const ImVec2 mouse = io.MousePos;
  const bool over_image = mouse.x >= x0 && mouse.x < x1 && mouse.y >= y0 && mouse.y < y1;
  const float split_x = x0 + std::round(split_ * float(w)) * image_scale_;

  if (!io.WantCaptureMouse && s.loaded) {
    if (drag_ == Drag::None && (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)) &&
        over_image) {
      if (view_ == View::Split && ImGui::IsMouseClicked(0) && std::abs(mouse.x - split_x) < 6) drag_ = Drag::Split;
      else if (ImGui::IsMouseClicked(0) && !io.KeyShift) drag_ = Drag::Orbit;
      else drag_ = Drag::Pan;
    }
    if (over_image && io.MouseWheel != 0) {
      zoomCamera(s.edited.camera, std::pow(0.9f, io.MouseWheel));
      markCameraMoved();
    }
  }
  if (drag_ != Drag::None) {
    const bool held = ImGui::IsMouseDown(0) || ImGui::IsMouseDown(1) || ImGui::IsMouseDown(2);
    const ImVec2 d = io.MouseDelta;
    if (!held) {
      drag_ = Drag::None;
      dirty_expected_ = true;  // the deferred reference render, now
    } else if (d.x != 0 || d.y != 0) {
      if (drag_ == Drag::Orbit) {
        orbitCamera(s.edited.camera, -0.4f * d.x, -0.4f * d.y);
        markCameraMoved();
      } else if (drag_ == Drag::Pan) {
        panCamera(s.edited.camera, d.x / image_scale_, d.y / image_scale_, w, h);
        markCameraMoved();
      } else if (drag_ == Drag::Split) {
        split_ = std::clamp((mouse.x - x0) / (float(w) * image_scale_), 0.0f, 1.0f);
      }
    }
  }

  if (ImGui::IsMouseClicked(0)) {
    ++clicks_;
    last_click_ = io.MousePos;
  }
  // Keys pressed since the last frame, even if already released (a quick tap
  // during a slow render would be lost in ImGui's key-down state).
  std::vector<int> keys;
  keys.swap(pressed_keys_);
  if (io.WantCaptureKeyboard) return;
  const auto pressed = [&](int key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); };
  if (pressed(GLFW_KEY_RIGHT) || pressed(GLFW_KEY_PAGE_DOWN) || pressed(GLFW_KEY_N)) selectScene(current_ + 1);
  if (pressed(GLFW_KEY_LEFT) || pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_P))
    selectScene(current_ + slots_.size() - 1);
  if (pressed(GLFW_KEY_1)) view_ = View::Yours;
  if (pressed(GLFW_KEY_2)) view_ = View::Reference;
  if (pressed(GLFW_KEY_3)) view_ = View::Difference;
  if (pressed(GLFW_KEY_4)) view_ = View::Split;
  if (pressed(GLFW_KEY_V)) view_ = View((int(view_) + 1) % 4);
  if (pressed(GLFW_KEY_I) && reference_) {
    show_reference_impl_ = !show_reference_impl_;
    dirty_actual_ = true;
  }
  if (pressed(GLFW_KEY_R) && s.loaded) {
    s.edited.camera = s.original.camera;
    markCameraMoved();
  }
  if (pressed(GLFW_KEY_B) && builder_) {
    builder_->request();
    build_started_ = true;
  }
  if (pressed(GLFW_KEY_S) || pressed(GLFW_KEY_F12)) takeScreenshot(nextScreenshotName());
  if (pressed(GLFW_KEY_Q) || pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Viewer::drawImageArea() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  const float area_w = std::max(1.0f, float(fb_w) - kPanelWidth), area_h = float(fb_h);
  const SceneSlot& s = slot();
  const int w = s.loaded ? s.edited.width : 256, h = s.loaded ? s.edited.height : 256;
  float scale = float(o_.scale);
  if (scale <= 0) {
    scale = std::floor(std::min(area_w / float(w), area_h / float(h)));
    scale = std::clamp(scale, 1.0f, 4.0f);
    if (float(w) > area_w || float(h) > area_h) scale = std::min(area_w / float(w), area_h / float(h));
  }
  image_scale_ = scale;
  image_x_ = std::floor(std::max(0.0f, (area_w - float(w) * scale) / 2));
  image_y_ = std::floor(std::max(0.0f, (area_h - float(h) * scale) / 2));
  const ImVec2 p0(image_x_, image_y_), p1(image_x_ + float(w) * scale, image_y_ + float(h) * scale);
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
  const std::string no_reference =
      "No reference image to show." + (expected_note_.empty() ? std::string() : "\n" + expected_note_);

  switch (view_) {
    case View::Yours:
      if (!actual_tex_.empty()) image(actual_tex_, 0, 1);
      else message(actual_.error, red);
      break;
    case View::Reference:
      if (!expected_tex_.empty()) image(expected_tex_, 0, 1);
      else message(no_reference, yellow);
      break;
    case View::Difference:
      if (!heat_tex_.empty()) image(heat_tex_, 0, 1);
      else if (actual_tex_.empty()) message(actual_.error, red);
      else message(no_reference, yellow);
      break;
    case View::Split: {
      const float u = std::round(split_ * float(w)) / float(w);
      if (!actual_tex_.empty()) image(actual_tex_, 0, u);
      else message(actual_.error, red, 0, u);
      if (!expected_tex_.empty()) image(expected_tex_, u, 1);
      else message(no_reference, yellow, u, 1);
      const float x = p0.x + u * (p1.x - p0.x);
      draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 255, 255, 200), 1);
      break;
    }
  }
  // The last action's result (saved, screenshot), under the image: the panel's
  // layout stays put.
  if (!message_.empty())
    draw->AddText(ImVec2(8, area_h - ImGui::GetFontSize() - 6),
                  message_is_error_ ? IM_COL32(255, 110, 100, 255) : IM_COL32(120, 230, 120, 255), message_.c_str());
  if (last_build_ && !last_build_->ok) drawBuildError();
}

void Viewer::drawBuildError() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  const float margin = 12;
  ImGui::SetNextWindowPos(ImVec2(margin, margin));
  ImGui::SetNextWindowSize(ImVec2(std::max(100.0f, float(fb_w) - kPanelWidth - 2 * margin), float(fb_h) - 2 * margin));
  ImGui::SetNextWindowBgAlpha(0.96f);
  ImGui::PushStyleColor(ImGuiCol_TitleBg, ImVec4(0.55f, 0.1f, 0.1f, 1));
  ImGui::PushStyleColor(ImGuiCol_TitleBgActive, ImVec4(0.65f, 0.12f, 0.12f, 1));
  ImGui::Begin("Build failed: your code does not compile", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PushStyleColor(ImGuiCol_Text, kYellow);
  ImGui::TextWrapped("Fix the first error and save: the viewer rebuilds and re-renders on its own.");
  ImGui::PopStyleColor();
  ImGui::TextColored(kGray, "%s", builder_ ? builder_->setup().describe().c_str() : "");
  ImGui::Separator();
  std::size_t start = 0;
  const std::string& text = last_build_->output;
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

bool colorEdit(const char* label, Color4& c) {
  float v[4] = {c.r, c.g, c.b, c.a};
  if (!ImGui::ColorEdit4(label, v, ImGuiColorEditFlags_Float)) return false;
  c = {v[0], v[1], v[2], v[3]};
  return true;
}

void Viewer::drawPanel() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  ImGui::SetNextWindowPos(ImVec2(float(fb_w) - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(fb_h)));
  ImGui::Begin("shadelab view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  SceneSlot& s = slot();

  // scene
  if (ImGui::ArrowButton("##prev", ImGuiDir_Left)) selectScene(current_ + slots_.size() - 1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next", ImGuiDir_Right)) selectScene(current_ + 1);
  ImGui::SameLine();
  ImGui::Text("%zu/%zu  %s", current_ + 1, slots_.size(), s.entry.id().c_str());
  if (s.loaded && !s.edited.title.empty()) ImGui::TextWrapped("%s", s.edited.title.c_str());
  if (!s.loaded) ImGui::TextColored(kRed, "%s", s.load_error.c_str());

  // status
  ImGui::Separator();
  if (builder_) {
    if (builder_->busy()) ImGui::TextColored(kYellow, "building your code... %.1f s", builder_->elapsed());
    else if (last_build_ && last_build_->ok) ImGui::TextColored(kGreen, "build ok (%.1f s)", last_build_->seconds);
    else if (last_build_) ImGui::TextColored(kRed, "BUILD FAILED: the compiler's messages are on the left");
    else ImGui::TextColored(kGray, "watching %s", (o_.root / "exercises").string().c_str());
  }
  ImGui::TextUnformatted("implementation:");
  ImGui::SameLine();
  if (ImGui::RadioButton("yours", !show_reference_impl_)) show_reference_impl_ = false, dirty_actual_ = true;
  ImGui::SameLine();
  if (!reference_) ImGui::BeginDisabled();
  if (ImGui::RadioButton("reference (I)", show_reference_impl_)) show_reference_impl_ = true, dirty_actual_ = true;
  if (!reference_) ImGui::EndDisabled();
  if (actual_.image) {
    ImGui::Text("rendered in %.1f ms (%s pipeline)", actual_.milliseconds, toString(s.edited.pipeline));
    if (actual_.numeric.any())
      ImGui::TextColored(kRed, "NaN %ld, Inf %ld, negative %ld values in the output (first at %d, %d)",
                         actual_.numeric.nan, actual_.numeric.inf, actual_.numeric.negative, actual_.numeric.first_x,
                         actual_.numeric.first_y);
    for (const std::string& e : actual_.gl_errors) ImGui::TextColored(kYellow, "GL reported %s", e.c_str());
  } else if (!actual_.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", actual_.error.c_str());
    ImGui::PopStyleColor();
  }
  if (comparison_) {
    const auto& t = s.edited.grading.tolerance;
    if (comparison_->passed)
      ImGui::TextColored(kGreen, "PASS  %g/%g pt", s.edited.grading.points, s.edited.grading.points);
    else
      ImGui::TextColored(kRed, "FAIL  0/%g pt", s.edited.grading.points);
    ImGui::TextWrapped("max error %g/255; %.3f%% of the pixels over %d/255 (allowed %.3f%%)",
                       double(comparison_->max_error), 100 * comparison_->failing_fraction, t.channel_threshold,
                       100 * t.max_failing_fraction);
    ImGui::PushStyleColor(ImGuiCol_Text, kGray);
    ImGui::TextWrapped("against the %s", expected_source_.c_str());
    ImGui::PopStyleColor();
  } else if (dirty_expected_) {
    ImGui::TextColored(kGray, "score: updates when the camera stops");
  } else if (!expected_note_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kGray);
    ImGui::TextWrapped("no score: %s", expected_note_.c_str());
    ImGui::PopStyleColor();
  }
  double avg = 0;
  for (double ms : frame_ms_) avg += ms;
  if (!frame_ms_.empty()) avg /= double(frame_ms_.size());
  ImGui::Text("frame %.1f ms (%.0f fps), last render %.1f ms", avg, avg > 0 ? 1000 / avg : 0.0, last_render_ms_);

  // view
  ImGui::Separator();
  int v = int(view_);
  ImGui::RadioButton("yours (1)", &v, int(View::Yours));
  ImGui::SameLine();
  ImGui::RadioButton("reference (2)", &v, int(View::Reference));
  ImGui::RadioButton("difference (3)", &v, int(View::Difference));
  ImGui::SameLine();
  ImGui::RadioButton("split (4)", &v, int(View::Split));
  view_ = View(v);
  if (view_ == View::Split) ImGui::SliderFloat("split", &split_, 0, 1, "%.2f");
  if (view_ == View::Difference) {
    const int threshold = s.loaded ? s.edited.grading.tolerance.channel_threshold : 1;
    std::uint8_t c[3];
    heatColor(threshold, threshold, c);
    ImGui::TextColored(ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1), "blue: within %d/255", threshold);
    ImGui::SameLine();
    heatColor(threshold + 1, threshold, c);
    ImGui::TextColored(ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1), "yellow");
    ImGui::SameLine();
    ImGui::TextUnformatted("to");
    ImGui::SameLine();
    heatColor(64, threshold, c);
    ImGui::TextColored(ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1), "red (64+)");
  }

  // edits
  if (s.loaded) {
    Scene& e = s.edited;
    ImGui::Separator();
    const auto allowed = allowedPipelines(e);
    if (ImGui::BeginCombo("pipeline", toString(e.pipeline))) {
      for (Pipeline p : allowed)
        if (ImGui::Selectable(toString(p), p == e.pipeline) && p != e.pipeline) e.pipeline = p, markEdited();
      ImGui::EndCombo();
    }
    if (e.lighting && e.pipeline != Pipeline::Gl) {
      int m = int(e.specular_model);
      if (ImGui::Combo("specular", &m, "blinn (n.h)\0phong (r.v)\0")) {
        e.specular_model = ex02::SpecularModel(m);
        markEdited();
      }
    }
    if (e.lighting && ImGui::CollapsingHeader("Materials", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (std::size_t i = 0; i < e.objects.size(); ++i) {
        Object& obj = e.objects[i];
        ImGui::PushID(int(i));
        if (e.objects.size() == 1 || ImGui::TreeNode("object", "object %zu: %s", i, obj.mesh_description.c_str())) {
          Material& m = obj.material;
          bool changed = colorEdit("ambient", m.ambient);
          changed |= colorEdit("diffuse", m.diffuse);
          changed |= colorEdit("specular", m.specular);
          changed |= colorEdit("emission", m.emission);
          changed |= ImGui::SliderFloat("shininess", &m.shininess, 0, 128, "%.1f");
          if (i == 0) {
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            shininess_widget_[0] = a.x, shininess_widget_[1] = a.y;
            shininess_widget_[2] = b.x - a.x, shininess_widget_[3] = b.y - a.y;
          }
          if (changed) markEdited();
          if (e.objects.size() != 1) ImGui::TreePop();
        }
        ImGui::PopID();
      }
    }
    if (e.lighting && ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (std::size_t i = 0; i < e.lights.size(); ++i) {
        Light& l = e.lights[i];
        ImGui::PushID(1000 + int(i));
        const char* kind = l.position.w == 0 ? "directional" : l.spot_cutoff != 180 ? "spot" : "point";
        if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "GL_LIGHT%zu (%s)", i, kind)) {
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
          if (!directional) {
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
          }
          if (changed) markEdited();
          ImGui::TreePop();
        }
        ImGui::PopID();
      }
      bool changed = colorEdit("global ambient", e.light_model.ambient);
      changed |= ImGui::Checkbox("local viewer", &e.light_model.local_viewer);
      ImGui::SameLine();
      changed |= ImGui::Checkbox("two-sided", &e.light_model.two_side);
      if (changed) markEdited();
    }
    ImGui::Separator();
    if (ImGui::Button("reset camera (R)")) {
      e.camera = s.original.camera;
      markCameraMoved();
    }
    ImGui::SameLine();
    if (ImGui::Button("reset edits")) {
      e = s.original;
      s.params_edited = false;
      markCameraMoved();
    }
    if (save_path_.empty() || save_for_ != s.entry.id()) {
      save_path_ = s.entry.name + "_edited.json";
      save_for_ = s.entry.id();
    }
    ImGui::SetNextItemWidth(kPanelWidth - 150);
    ImGui::InputText("##save", &save_path_);
    ImGui::SameLine();
    if (ImGui::Button("save as JSON")) {
      try {
        saveScene(e, save_path_);
        message_ = "saved " + fs::absolute(save_path_).string();
        message_is_error_ = false;
      } catch (const std::exception& error) {
        message_ = error.what();
        message_is_error_ = true;
      }
    }
  }

  if (s.loaded && ImGui::CollapsingHeader("Functions this scene calls")) {
    if (actual_.calls.empty()) ImGui::TextUnformatted("(known once your code has rendered it)");
    for (const std::string& f : actual_.calls) ImGui::BulletText("%s", f.c_str());
  }
  if (ImGui::CollapsingHeader("Keys and mouse")) {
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
  ImGui::End();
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
    message_ = "screenshot " + fs::absolute(file).string();
    message_is_error_ = false;
    std::cout << "wrote " << file.string() << " (window " << w << "x" << h << "; the scene's image at "
              << image_x_ << "," << image_y_ << ", zoom " << image_scale_ << ")" << std::endl;
  } catch (const std::exception& e) {
    message_ = e.what();
    message_is_error_ = true;
    std::cerr << "shadelab-view: " << e.what() << "\n";
  }
}

nlohmann::json Viewer::status() const {
  using nlohmann::json;
  const SceneSlot& s = slot();
  json out;
  out["scene"] = s.entry.id();
  out["file"] = s.entry.file.string();
  out["index"] = current_;
  out["count"] = slots_.size();
  out["implementation"] = show_reference_impl_ && reference_ ? "reference" : "yours";
  out["view"] = viewName(view_);
  out["edited"] = s.loaded && s.modified();
  if (s.loaded) {
    out["pipeline"] = toString(s.edited.pipeline);
    json shininess = json::array();
    for (const Object& o : s.edited.objects) shininess.push_back(o.material.shininess);
    out["shininess"] = shininess;
  } else {
    out["scene_error"] = s.load_error;
  }
  json build;
  if (!builder_) build["state"] = "none";
  else if (builder_->busy()) build["state"] = "building";
  else if (!last_build_) build["state"] = build_started_ ? "building" : "idle";
  else build["state"] = last_build_->ok ? "ok" : "failed";
  if (last_build_) {
    build["ok"] = last_build_->ok;
    build["output"] = last_build_->output;
    build["seconds"] = last_build_->seconds;
    build["module"] = last_build_->module.string();
  }
  if (builder_) build["how"] = builder_->setup().describe();
  out["build"] = build;
  json render;
  render["ok"] = actual_.image.has_value();
  render["message"] = actual_.error;
  render["milliseconds"] = actual_.milliseconds;
  render["renderer"] = actual_.renderer;
  out["render"] = render;
  if (comparison_) {
    out["comparison"] = {{"against", expected_source_},
                         {"passed", comparison_->passed},
                         {"max_error", comparison_->max_error},
                         {"failing_fraction", comparison_->failing_fraction}};
  } else {
    out["comparison"] = nullptr;
    out["no_comparison"] = expected_note_;
  }
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  out["window"] = {{"width", w}, {"height", h}};
  out["image_rect"] = {{"x", image_x_},
                       {"y", image_y_},
                       {"scale", image_scale_},
                       {"width", s.loaded ? s.edited.width : 0},
                       {"height", s.loaded ? s.edited.height : 0}};
  out["message"] = message_;
  if (frames_after_edit_ >= 0) out["frames_after_edit"] = frames_after_edit_;
  // Frame numbers: the one drawn last, the last with a render, the last with an edit.
  out["frame"] = frame_;
  out["rendered_frame"] = rendered_frame_;
  out["edited_frame"] = edited_frame_;
  if (s.loaded) {
    const Camera& c = s.edited.camera;
    out["camera"] = {{"eye", {c.eye.x, c.eye.y, c.eye.z}}, {"target", {c.target.x, c.target.y, c.target.z}}};
  }
  out["clicks"] = {{"count", clicks_}, {"x", last_click_.x}, {"y", last_click_.y}};
  out["pending_render"] = dirty_actual_ || dirty_expected_;  // the next frame renders
  // Where widgets are, for tests that drive the window with synthetic input.
  out["widgets"] = {{"shininess",
                     {{"x", shininess_widget_[0]}, {"y", shininess_widget_[1]},
                      {"width", shininess_widget_[2]}, {"height", shininess_widget_[3]}}}};
  return out;
}

void Viewer::writeStatus(bool force) {
  if (o_.status_file.empty()) return;
  nlohmann::json st = status();
  const std::string text = st.dump(2);
  if (!force && text == last_status_) return;
  last_status_ = text;
  try {
    writeFileAtomically(o_.status_file, text + "\n");
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: " << e.what() << "\n";
  }
}

int Viewer::run() {
  if (!findScenes()) return 2;
  // The first scene now (its size sizes the window, a bad --set is a usage error);
  // the others when they are shown.
  if (!loadSlot(slots_[0]) && !o_.settings.empty() && slots_[0].load_error.rfind("--set", 0) == 0) {
    std::cerr << "shadelab-view: " << slots_[0].load_error << "\n";
    return 2;
  }
  if (!o_.save.empty()) {
    if (!slots_[0].loaded) {
      std::cerr << "shadelab-view: " << slots_[0].load_error << "\n";
      return 2;
    }
    try {
      saveScene(slots_[0].edited, o_.save);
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
  loadReferenceImplementation();
  show_reference_impl_ = o_.show_reference_implementation && reference_;
  startStudentImplementation();
  if (o_.show_reference_implementation && !reference_)
    std::cerr << "shadelab-view: no reference implementation (" << (o_.build_dir / "modules").string()
              << "/shadelab_solutions.so); showing yours\n";

  const bool scripted = !o_.screenshot.empty() || o_.frames > 0;
  int frames_wanted = std::max(1, o_.frames > 0 ? o_.frames : 2);
  bool then_applied = false;
  const double timeout = o_.timeout_seconds > 0 ? o_.timeout_seconds : scripted ? 120 : 0;
  int settled_frames = 0;
  int exit_code = 0;
  bool wait = false;
  while (!glfwWindowShouldClose(window_)) {
    if (scripted || !wait) glfwPollEvents();
    else glfwWaitEventsTimeout(0.25);
    const auto frame_start = Clock::now();
    ++frame_;

    pollBuild();
    if (o_.spin_degrees != 0 && slot().loaded) {
      orbitCamera(slot().edited.camera, o_.spin_degrees, 0);
      markCameraMoved();
    }
    const bool rendered = dirty_actual_ || dirty_expected_;
    renderIfNeeded();
    if (frames_after_edit_ >= 0) ++frames_after_edit_;
    uploadTextures();

    uploadHeatmap();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawImageArea();
    drawPanel();
    handleInput();
    ImGui::Render();
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    gl_.glViewport(0, 0, fb_w, fb_h);
    gl_.glClearColor(0.11f, 0.11f, 0.13f, 1);
    gl_.glClear(GL_COLOR_BUFFER_BIT);
    imgui_renderer_->render(ImGui::GetDrawData());

    bool done = false;
    if (scripted && settled()) {
      if (++settled_frames >= frames_wanted) {
        if (!o_.then_settings.empty() && !then_applied) {
          if (!o_.screenshot_before.empty()) takeScreenshot(o_.screenshot_before);
          try {
            for (const std::string& setting : o_.then_settings) applySetting(slot().edited, setting);
          } catch (const std::exception& e) {
            std::cerr << "shadelab-view: " << e.what() << "\n";
            exit_code = 2;
            break;
          }
          markEdited();  // what a panel widget does
          then_applied = true;
          frames_after_edit_ = 0;
          settled_frames = 0;
          frames_wanted = 1;  // the screenshot of the next frame
        } else {
          if (!o_.screenshot.empty()) takeScreenshot(o_.screenshot);
          done = true;
        }
      }
    }
    writeStatus(done);
    glfwSwapBuffers(window_);

    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
    frame_ms_.push_back(ms);
    if (frame_ms_.size() > 30) frame_ms_.pop_front();
    if (rendered) all_frame_ms_.push_back(ms);
    if (done) break;
    if (timeout > 0 && secondsSince(started_) > timeout) {
      std::cerr << "shadelab-view: gave up after " << timeout << " s: the viewer did not become idle"
                << (o_.wait_build_ok ? " with a build that compiles" : "") << "\n";
      exit_code = 3;
      break;
    }
    // Idle (nothing to render, no build running, no drag): wait for events.
    wait = !dirty_actual_ && !dirty_expected_ && drag_ == Drag::None && !(builder_ && builder_->busy()) &&
           !ImGui::IsAnyItemActive();
  }

  if (!o_.frame_stats.empty()) {
    nlohmann::json stats;
    stats["frames_with_render_ms"] = all_frame_ms_;
    stats["render_ms"] = all_render_ms_;
    stats["scene_render_ms"] = all_scene_ms_;
    std::vector<double> sorted = all_frame_ms_;
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty()) {
      stats["median_frame_ms"] = sorted[sorted.size() / 2];
      stats["p90_frame_ms"] = sorted[std::min(sorted.size() - 1, sorted.size() * 9 / 10)];
    }
    stats["scene"] = slot().entry.id();
    stats["size"] = {slot().edited.width, slot().edited.height};
    stats["pipeline"] = toString(slot().edited.pipeline);
    stats["renderer"] = actual_.renderer;
    try {
      writeFileAtomically(o_.frame_stats, stats.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::cerr << "shadelab-view: " << e.what() << "\n";
    }
  }
  return exit_code;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace shadelab::viewer

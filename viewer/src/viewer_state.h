// What the viewer shows and why, without a window: the scene list and each
// scene's edits, the implementations (the student's module, rebuilt on change,
// and the reference), the last render and its comparison, the view, the last
// action's message. The window (viewer.cpp) draws it and turns input into the
// calls below; tests drive it directly (tests/viewer/viewer_state_test.cpp).
#pragma once

#include "module_builder.h"
#include "viewer.h"

#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/compare.h"
#include "shadelab/grader/tolerance.h"
#include "shadelab/image.h"
#include "shadelab/implementation.h"
#include "shadelab/render.h"
#include "shadelab/scene.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::viewer {

const char* viewName(View view);

// A scene given as a file: the folder above scenes/ holds refs/ (catalogue.cpp's layout).
grader::SceneEntry entryForFile(const std::filesystem::path& file);

// One scene of the list, loaded when first shown; its edits stay while others are shown.
struct SceneSlot {
  grader::SceneEntry entry;
  bool loaded = false;
  std::string load_error;
  Scene original, edited;
  grader::Grading grading;     // the scene's points and tolerance (shadelab/grader/tolerance.h)
  bool params_edited = false;  // a material, light or model changed (the camera and size are compared)
  bool reference_read = false;
  std::optional<Image> stored_reference;
  Image envelope;  // its slack where the scene is stiff (shadelab/grader/envelope.h); empty: none
  std::string stored_reference_error;

  bool modified() const;
};

// One render with one implementation, student code's failures caught and named
// as the grader names them (grader::renderCaught).
struct Rendered {
  std::optional<Image> image;
  std::string error;  // why there is no image
  double milliseconds = 0;
  std::string renderer;
  std::vector<std::string> gl_errors;
  NumericIssues numeric;
  std::vector<std::string> calls;  // what the framework called (the student's module records them)
  std::vector<LookMaterial> looks;  // looks (EX2.18): the material each was drawn with
};

Rendered renderWith(const Scene& scene, const Implementation& implementation);

// What the window shows for the current scene.
struct Shown {
  Rendered actual;                 // the shown implementation's render
  std::optional<Image> expected;   // the stored reference, or the reference implementation's live render
  std::string expected_source;     // which of the two
  std::string expected_note;       // why there is no expected image
  std::optional<grader::Comparison> comparison;
};

// Frame and render times, for the panel and --frame-stats.
struct Timings {
  std::deque<double> recent_frame_ms;          // the last 30 frames
  std::vector<double> frames_with_render_ms;   // every frame that rendered
  std::vector<double> render_ms;               // the viewer's renders (both implementations, comparison)
  std::vector<double> scene_render_ms;         // renderScene's own time: drawing, shading, read-back
  double last_render_ms = 0;

  void addFrame(double ms, bool rendered);
  double averageFrameMs() const;
};

class ViewerState {
 public:
  explicit ViewerState(ViewerOptions options);
  ~ViewerState();  // removes the module copies
  ViewerState(const ViewerState&) = delete;
  ViewerState& operator=(const ViewerState&) = delete;

  const ViewerOptions& options() const { return o_; }

  // ---- the scene list ----
  // Fills the list from the options' scenes (files, ids, names, patterns; none:
  // every public scene). False, with the reason written to `errors`, when a
  // name matches nothing or there are no scenes.
  bool findScenes(std::ostream& errors);
  // Loads a slot (once) and applies the options' --set settings to it.
  bool loadSlot(SceneSlot& slot);
  void selectScene(std::size_t index);  // wraps around
  void nextScene() { selectScene(current_ + 1); }
  void previousScene() { selectScene(current_ + slots_.size() - 1); }
  SceneSlot& slot() { return slots_[current_]; }
  const SceneSlot& slot() const { return slots_[current_]; }
  SceneSlot& slotAt(std::size_t index) { return slots_[index]; }
  std::size_t current() const { return current_; }
  std::size_t count() const { return slots_.size(); }

  // ---- edits of the current scene ----
  void markEdited();       // a parameter changed: both images are stale
  void markCameraMoved();  // the camera changed: both images are stale
  void cameraReleased() { dirty_expected_ = true; }  // a drag ended: the deferred reference render, now
  void resetCamera();
  void resetEdits();
  // The scripted --then-set: the settings as a panel widget applies them. Throws SettingError.
  void applyScriptedEdit(const std::vector<std::string>& settings);
  // Saves the edited scene as a scene file; the message says where, or why not.
  void saveEdited(const std::filesystem::path& file);
  // The materials practical (docs/viewer.md, "Looks"): the material the look
  // of the current scene's object `index` (every object of that look) is drawn
  // with instead of your lookMaterial, until written or reset.
  void tryLook(std::size_t index, const Material& material);
  // Writes that object's tried material into exercises/02_lighting/lighting.cpp
  // as the return of its look's case (look_source.h), drops the trial and
  // rebuilds; the message says what was written, or why not.
  void writeLook(std::size_t index);

  // ---- implementations ----
  void loadReferenceImplementation();
  // The options' implementation: a module to load, or the student's exercises,
  // loaded when up to date and built (on a background thread) when not.
  void startStudentImplementation();
  void loadStudentModule(const std::filesystem::path& module);
  bool hasReference() const { return reference_ != nullptr; }
  bool showingReference() const { return show_reference_impl_ && reference_; }
  void showReference(bool on);
  const Implementation* shownImplementation() const;
  const std::string& studentError() const { return student_error_; }

  // ---- the module build ----
  const ModuleBuilder* builder() const { return builder_.get(); }
  void requestBuild();
  // Starts a build when the sources changed and takes a finished one's result.
  void pollBuild();
  // A finished build: its module is loaded when it compiled; one that does not
  // load counts as failed, with the reason added to the output.
  void takeBuildResult(BuildResult result);
  const std::optional<BuildResult>& lastBuild() const { return last_build_; }
  bool buildFailed() const { return last_build_ && !last_build_->ok; }
  // The shown scene's exercise when your module runs it as stubs (its source
  // did not compile), else null; the reference implementation has none.
  const UncompiledExercise* shownSceneUncompiled() const;
  // The compiler's messages cover the image: nothing linked, or this scene's source is broken.
  bool showBuildOutput() const { return buildFailed() || shownSceneUncompiled() != nullptr; }
  bool buildBusy() const { return builder_ && builder_->busy(); }

  // ---- rendering ----
  bool pendingRender() const { return dirty_actual_ || dirty_expected_; }
  bool expectedPending() const { return dirty_expected_; }
  // Renders what is stale. While the camera moves (`camera_moving`), the
  // reference's live render waits unless the view shows it. The caller makes
  // sure no window context is current.
  void render(bool camera_moving);
  const Shown& shown() const { return shown_; }
  // Idle for a scripted run: no build running or awaited, nothing left to render.
  bool settled() const;

  // ---- what is shown ----
  View view() const { return view_; }
  void setView(View view) { view_ = view; }
  float& split() { return split_; }
  float split() const { return split_; }
  void setMessage(std::string text, bool is_error);
  const std::string& message() const { return message_; }
  bool messageIsError() const { return message_is_error_; }

  // ---- frames ----
  void beginFrame() { ++frame_; }
  void endRenderStep() { if (frames_after_edit_ >= 0) ++frames_after_edit_; }
  long frame() const { return frame_; }
  Timings& timings() { return timings_; }
  const Timings& timings() const { return timings_; }

  // The state for --status-file (the window adds its size, the image's place,
  // clicks and widget positions).
  nlohmann::json status() const;

 private:
  ViewerOptions o_;
  std::vector<SceneSlot> slots_;
  std::size_t current_ = 0;

  // implementations
  std::vector<std::unique_ptr<Implementation>> student_modules_;  // every one loaded stays mapped
  const Implementation* student_ = nullptr;
  std::string student_error_;  // why there is no student module
  std::unique_ptr<Implementation> reference_;
  bool show_reference_impl_ = false;
  std::filesystem::path module_copies_;

  // the build
  std::unique_ptr<ModuleBuilder> builder_;
  std::unique_ptr<SourceWatcher> watcher_;
  std::chrono::steady_clock::time_point last_watch_ = std::chrono::steady_clock::now();
  std::optional<BuildResult> last_build_;
  bool build_started_ = false;

  // what is shown
  bool dirty_actual_ = true, dirty_expected_ = true;
  Shown shown_;
  View view_;
  float split_;
  std::string message_;  // the last action's result (saved, screenshot ...)
  bool message_is_error_ = false;

  // frames, for the status file: the one drawn last, the last with a render, the last with an edit
  long frame_ = 0, rendered_frame_ = -1, edited_frame_ = -1;
  int frames_after_edit_ = -1;  // frames drawn since a scripted --then-set edit
  Timings timings_;

  void renderActual();
  void findExpected(SceneSlot& slot);
};

}  // namespace shadelab::viewer

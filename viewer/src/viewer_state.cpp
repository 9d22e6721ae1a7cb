#include "viewer_state.h"

#include "look_source.h"
#include "shadelab/scene_names.h"

#include "scene_edit.h"
#include "shadelab/scene_writer.h"

#include "shadelab/grader/envelope.h"
#include "shadelab/grader/render_caught.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <iostream>

namespace shadelab::viewer {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* viewName(View v) {
  switch (v) {
    case View::Yours: return "yours";
    case View::Reference: return "reference";
    case View::Difference: return "difference";
    case View::Split: return "split";
  }
  return "?";
}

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

namespace {

SceneSlot slotFor(grader::SceneEntry entry) {
  SceneSlot s;
  s.entry = std::move(entry);
  return s;
}

}  // namespace

bool SceneSlot::modified() const {
  return params_edited || !sameCamera(original.camera, edited.camera) || original.width != edited.width ||
         original.height != edited.height || original.pipeline != edited.pipeline;
}

Rendered renderWith(const Scene& scene, const Implementation& impl) {
  grader::CaughtRender caught = grader::renderCaught(scene, impl);
  Rendered out;
  if (caught.outcome == grader::Outcome::Rendered) {
    RenderResult& r = caught.render;
    out.image = std::move(r.image);
    out.milliseconds = r.milliseconds;
    out.renderer = r.gl.renderer;
    out.gl_errors = std::move(r.gl_errors);
    out.numeric = r.numeric;
    out.looks = std::move(r.looks);
  } else {
    out.error = std::move(caught.message);
  }
  out.calls = Implementation::takeCalls();
  return out;
}

void Timings::addFrame(double ms, bool rendered) {
  recent_frame_ms.push_back(ms);
  if (recent_frame_ms.size() > 30) recent_frame_ms.pop_front();
  if (rendered) frames_with_render_ms.push_back(ms);
}

double Timings::averageFrameMs() const {
  double sum = 0;
  for (double ms : recent_frame_ms) sum += ms;
  return recent_frame_ms.empty() ? 0 : sum / double(recent_frame_ms.size());
}

ViewerState::ViewerState(ViewerOptions options)
    : o_(std::move(options)), view_(o_.view), split_(o_.split) {}

ViewerState::~ViewerState() {
  if (!module_copies_.empty()) {
    std::error_code error;
    fs::remove_all(module_copies_, error);
  }
}

// ---- the scene list ----

bool ViewerState::findScenes(std::ostream& errors) {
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
        errors << "shadelab-view: " << arg << ": no such scene file, id, name or pattern under "
               << o_.root.string() << " (`shadelab list` shows the scenes)\n";
        return false;
      }
      for (auto& e : matches) slots_.push_back(slotFor(std::move(e)));
    }
  }
  if (slots_.empty()) {
    errors << "shadelab-view: no scenes under " << (o_.root / "exercises").string() << "\n";
    return false;
  }
  return true;
}

bool ViewerState::loadSlot(SceneSlot& s) {
  if (s.loaded || !s.load_error.empty()) return s.loaded;
  try {
    s.original = loadScene(s.entry.file);
    s.grading = grader::sceneGrading(s.original);
    s.edited = s.original;
    for (const std::string& setting : o_.settings) applySetting(s.edited, setting);
    s.params_edited = !o_.settings.empty();
    s.loaded = true;
  } catch (const std::exception& e) {
    s.load_error = e.what();
  }
  return s.loaded;
}

void ViewerState::selectScene(std::size_t index) {
  if (slots_.empty()) return;
  current_ = index % slots_.size();
  dirty_actual_ = dirty_expected_ = true;
}

// ---- edits ----

void ViewerState::markEdited() {
  slot().params_edited = true;
  dirty_actual_ = dirty_expected_ = true;
  edited_frame_ = frame_;
}

void ViewerState::markCameraMoved() { dirty_actual_ = dirty_expected_ = true; }

void ViewerState::resetCamera() {
  SceneSlot& s = slot();
  if (!s.loaded) return;
  s.edited.camera = s.original.camera;
  markCameraMoved();
}

void ViewerState::resetEdits() {
  SceneSlot& s = slot();
  if (!s.loaded) return;
  s.edited = s.original;
  s.params_edited = false;
  markCameraMoved();
}

void ViewerState::applyScriptedEdit(const std::vector<std::string>& settings) {
  loadSlot(slot());
  for (const std::string& setting : settings) applySetting(slot().edited, setting);
  markEdited();
  frames_after_edit_ = 0;
}

void ViewerState::saveEdited(const fs::path& file) {
  try {
    saveScene(slot().edited, file);
    setMessage("saved " + fs::absolute(file).string(), false);
  } catch (const std::exception& error) {
    setMessage(error.what(), true);
  }
}

void ViewerState::tryLook(std::size_t index, const Material& material) {
  const Object& object = slot().edited.objects.at(index);
  if (!object.look) return;
  // A look is one material: every object of that look is drawn with the trial.
  for (Object& o : slot().edited.objects)
    if (o.look == object.look) o.look_trial = material;
  markEdited();
}

void ViewerState::writeLook(std::size_t index) {
  Object& object = slot().edited.objects.at(index);
  if (!object.look || !object.look_trial) return setMessage("no material tried for this object", true);
  const fs::path file = o_.root / "exercises" / "02_lighting" / "lighting.cpp";
  const MaterialLook look = *object.look;
  const Material tried = *object.look_trial;
  try {
    writeLookInto(file, look, tried);
  } catch (const std::exception& error) {
    return setMessage(error.what(), true);
  }
  // Every object of this look is drawn from the file from now on.
  for (Object& o : slot().edited.objects)
    if (o.look == look) o.look_trial.reset();
  setMessage("wrote " + std::string(scene_names::nameOf(scene_names::kMaterialLooks, look)) + "'s material into " +
                 file.string() + ": " + lookReturnStatement(tried),
             false);
  markEdited();
  requestBuild();
}

void ViewerState::setMessage(std::string text, bool is_error) {
  message_ = std::move(text);
  message_is_error_ = is_error;
}

// ---- implementations ----

void ViewerState::loadReferenceImplementation() {
  const fs::path module = resolveImplementation("solutions", o_.build_dir / "modules");
  if (!fs::exists(module)) return;  // a student kit has none
  try {
    reference_ = Implementation::load(module);
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: the reference implementation is not usable: " << e.what() << "\n";
  }
  show_reference_impl_ = o_.show_reference_implementation && reference_;
}

void ViewerState::loadStudentModule(const fs::path& module) {
  // dlopen caches by path: a rebuilt module is loaded from a fresh copy, named
  // uniquely in the process (a test makes several states).
  static std::atomic<int> copies{0};
  try {
    if (module_copies_.empty()) {
      module_copies_ = fs::temp_directory_path() / ("shadelab-view-" + std::to_string(getpid()));
      fs::create_directories(module_copies_);
    }
    const fs::path copy = module_copies_ / ("module-" + std::to_string(++copies) + ".so");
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

void ViewerState::startStudentImplementation() {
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
  if (build_now) requestBuild();
  if (!o_.watch) watcher_.reset();
}

void ViewerState::showReference(bool on) {
  show_reference_impl_ = on && reference_;
  dirty_actual_ = true;
}

const Implementation* ViewerState::shownImplementation() const {
  return show_reference_impl_ && reference_ ? reference_.get() : student_;
}

const UncompiledExercise* ViewerState::shownSceneUncompiled() const {
  if (!last_build_ || !last_build_->ok || shownImplementation() != student_ || student_ == nullptr) return nullptr;
  return last_build_->uncompiledExercise(slot().entry.exercise);
}

// ---- the module build ----

void ViewerState::requestBuild() {
  if (!builder_) return;
  builder_->request();
  build_started_ = true;
}

void ViewerState::pollBuild() {
  if (!builder_) return;
  if (watcher_ && std::chrono::duration<double>(Clock::now() - last_watch_).count() > 0.25) {
    last_watch_ = Clock::now();
    if (watcher_->changed()) requestBuild();
  }
  if (auto result = builder_->take()) takeBuildResult(std::move(*result));
}

void ViewerState::takeBuildResult(BuildResult result) {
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

bool ViewerState::settled() const {
  if (builder_ && (builder_->busy() || (build_started_ && !last_build_))) return false;
  if (o_.wait_build_ok && builder_ && !(last_build_ && last_build_->complete())) return false;
  if (o_.spin_degrees != 0) return true;
  return !pendingRender();
}

// ---- rendering ----

void ViewerState::renderActual() {
  const Implementation* impl = shownImplementation();
  if (const UncompiledExercise* broken = shownSceneUncompiled()) {
    // As batch grading says it: the scene's own source did not compile.
    shown_.actual = {};
    shown_.actual.error = "compile error: " + broken->first_error;
  } else if (impl != nullptr) {
    shown_.actual = renderWith(slot().edited, *impl);
    if (shown_.actual.image) timings_.scene_render_ms.push_back(shown_.actual.milliseconds);
  } else {
    shown_.actual = {};
    shown_.actual.error = !student_error_.empty()       ? student_error_
                          : buildBusy()                 ? "building your code..."
                          : buildFailed()               ? "your code does not compile (see the build output)"
                                                        : "no implementation module loaded";
  }
}

// The stored reference while the scene is as its file says, else the reference
// implementation's live render.
void ViewerState::findExpected(SceneSlot& s) {
  shown_.expected.reset();
  shown_.expected_note.clear();
  if (!s.modified()) {
    if (!s.reference_read) {
      s.reference_read = true;
      try {
        if (fs::exists(s.entry.reference)) {
          s.stored_reference = readImage(s.entry.reference);
          s.envelope = grader::loadEnvelope(s.entry);
        } else s.stored_reference_error = "no reference image " + s.entry.reference.string();
      } catch (const std::exception& e) {
        s.stored_reference_error = e.what();
      }
    }
    if (s.stored_reference) {
      shown_.expected = s.stored_reference;
      shown_.expected_source = "stored reference " + s.entry.reference.filename().string();
    } else {
      shown_.expected_source.clear();
      shown_.expected_note = s.stored_reference_error;
    }
  }
  if (!shown_.expected && reference_ && (s.modified() || !s.stored_reference)) {
    Rendered r = renderWith(s.edited, *reference_);
    if (r.image) {
      shown_.expected = std::move(r.image);
      shown_.expected_source = "reference implementation, rendered live";
    } else {
      shown_.expected_note = "the reference implementation failed: " + r.error;
    }
  } else if (!shown_.expected && s.modified()) {
    shown_.expected_source.clear();
    shown_.expected_note = "the scene is edited and there is no reference implementation to render it";
  }
}

void ViewerState::render(bool camera_moving) {
  if (!pendingRender()) return;
  const auto start = Clock::now();
  SceneSlot& s = slot();
  if (!loadSlot(s)) {
    shown_.actual = {};
    shown_.actual.error = s.load_error;
    shown_.expected.reset();
    shown_.comparison.reset();
    dirty_actual_ = dirty_expected_ = false;
    return;
  }
  if (dirty_actual_) {
    renderActual();
    dirty_actual_ = false;
  }
  const bool defer_expected = camera_moving && view_ == View::Yours && s.modified();
  if (dirty_expected_ && !defer_expected) {
    findExpected(s);
    dirty_expected_ = false;
  }
  shown_.comparison.reset();
  // As the grader compares: the stored reference with its envelope; a live
  // render of an edited scene has none.
  const bool stored = !s.modified() && s.stored_reference;
  if (shown_.actual.image && shown_.expected && !dirty_expected_)
    shown_.comparison = grader::compareImages(*shown_.actual.image, *shown_.expected, s.grading.tolerance,
                                              stored ? s.envelope : Image());
  timings_.last_render_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  timings_.render_ms.push_back(timings_.last_render_ms);
  rendered_frame_ = frame_;
}

// ---- the status file ----

nlohmann::json ViewerState::status() const {
  using nlohmann::json;
  const SceneSlot& s = slot();
  json out;
  out["scene"] = s.entry.id();
  out["file"] = s.entry.file.string();
  out["index"] = current_;
  out["count"] = slots_.size();
  out["implementation"] = showingReference() ? "reference" : "yours";
  out["view"] = viewName(view_);
  out["edited"] = s.loaded && s.modified();
  if (s.loaded) {
    out["pipeline"] = toString(s.edited.pipeline);
    json shininess = json::array();
    for (const Object& o : s.edited.objects) shininess.push_back(o.material.shininess);
    out["shininess"] = shininess;
    const Camera& c = s.edited.camera;
    out["camera"] = {{"eye", {c.eye.x, c.eye.y, c.eye.z}}, {"target", {c.target.x, c.target.y, c.target.z}}};
  } else {
    out["scene_error"] = s.load_error;
  }
  json build;
  if (builder_ && builder_->busy()) build["state"] = "building";
  else if (last_build_) build["state"] = !last_build_->ok ? "failed" : last_build_->complete() ? "ok" : "partial";
  else if (!builder_) build["state"] = "none";
  else build["state"] = build_started_ ? "building" : "idle";
  if (last_build_) {
    build["ok"] = last_build_->ok;
    json uncompiled = json::array();
    for (const UncompiledExercise& u : last_build_->uncompiled)
      uncompiled.push_back({{"exercise", u.exercise}, {"source", u.source}, {"first_error", u.first_error}});
    build["uncompiled"] = uncompiled;
    build["output"] = last_build_->output;
    build["seconds"] = last_build_->seconds;
    build["module"] = last_build_->module.string();
  }
  if (builder_) build["how"] = builder_->setup().describe();
  out["build"] = build;
  const Rendered& a = shown_.actual;
  out["render"] = {{"ok", a.image.has_value()}, {"message", a.error}, {"milliseconds", a.milliseconds},
                   {"renderer", a.renderer}};
  if (shown_.comparison) {
    out["comparison"] = {{"against", shown_.expected_source},
                         {"passed", shown_.comparison->passed},
                         {"max_error", shown_.comparison->max_error},
                         {"failing_fraction", shown_.comparison->failing_fraction}};
  } else {
    out["comparison"] = nullptr;
    out["no_comparison"] = shown_.expected_note;
  }
  out["message"] = message_;
  if (frames_after_edit_ >= 0) out["frames_after_edit"] = frames_after_edit_;
  out["frame"] = frame_;
  out["rendered_frame"] = rendered_frame_;
  out["edited_frame"] = edited_frame_;
  out["pending_render"] = pendingRender();  // the next frame renders
  return out;
}

}  // namespace shadelab::viewer

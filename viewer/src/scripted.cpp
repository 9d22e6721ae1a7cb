#include "scripted.h"

#include "scene_edit.h"

#include "shadelab/atomic_file.h"

#include <algorithm>
#include <iostream>

namespace shadelab::viewer {

namespace fs = std::filesystem;

ScriptedRun::ScriptedRun(const ViewerOptions& options)
    : o_(options),
      active_(!options.screenshot.empty() || options.frames > 0),
      timeout_(options.timeout_seconds > 0 ? options.timeout_seconds : active_ ? 120 : 0),
      frames_wanted_(std::max(1, options.frames > 0 ? options.frames : 2)) {}

bool ScriptedRun::pastTimeout() const {
  return timeout_ > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() > timeout_;
}

ScriptedRun::Step ScriptedRun::afterFrame(ViewerState& state, bool settled,
                                          const std::function<void(const fs::path&)>& screenshot) {
  if (!active_ || !settled || ++settled_frames_ < frames_wanted_) return Step::Continue;
  if (!o_.then_settings.empty() && !then_applied_) {
    if (!o_.screenshot_before.empty()) screenshot(o_.screenshot_before);
    try {
      state.applyScriptedEdit(o_.then_settings);  // what a panel widget does
    } catch (const std::exception& e) {
      std::cerr << "shadelab-view: " << e.what() << "\n";
      return Step::BadEdit;
    }
    then_applied_ = true;
    settled_frames_ = 0;
    frames_wanted_ = 1;  // the screenshot of the next frame
    return Step::Continue;
  }
  if (!o_.screenshot.empty()) screenshot(o_.screenshot);
  return Step::Finished;
}

void StatusFile::write(const nlohmann::json& status, bool force) {
  if (file_.empty()) return;
  const std::string text = status.dump(2);
  if (!force && text == last_) return;
  last_ = text;
  try {
    writeFileAtomically(file_, text + "\n");
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: " << e.what() << "\n";
  }
}

nlohmann::json frameStats(const ViewerState& state) {
  const Timings& t = state.timings();
  nlohmann::json stats;
  stats["frames_with_render_ms"] = t.frames_with_render_ms;
  stats["render_ms"] = t.render_ms;
  stats["scene_render_ms"] = t.scene_render_ms;
  std::vector<double> sorted = t.frames_with_render_ms;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) {
    stats["median_frame_ms"] = sorted[sorted.size() / 2];
    stats["p90_frame_ms"] = sorted[std::min(sorted.size() - 1, sorted.size() * 9 / 10)];
  }
  const SceneSlot& s = state.slot();
  stats["scene"] = s.entry.id();
  stats["size"] = {s.edited.width, s.edited.height};
  stats["pipeline"] = toString(s.edited.pipeline);
  stats["renderer"] = state.shown().actual.renderer;
  return stats;
}

void writeFrameStats(const fs::path& file, const ViewerState& state) {
  try {
    writeFileAtomically(file, frameStats(state).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: " << e.what() << "\n";
  }
}

}  // namespace shadelab::viewer

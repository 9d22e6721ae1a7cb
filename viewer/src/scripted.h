// The viewer's scripted mode, as tests/viewer/viewer_test.cpp drives it under
// Xvfb: --screenshot after --frames idle frames, --then-set (an edit as the
// panel makes it, and the very next frame's screenshot), --timeout, the
// --status-file kept up to date, and --frame-stats written at exit.
// Window-free: the window takes the screenshots this decides on.
#pragma once

#include "viewer.h"
#include "viewer_state.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

namespace shadelab::viewer {

class ScriptedRun {
 public:
  explicit ScriptedRun(const ViewerOptions& options);

  // A scripted run (a screenshot or a frame count was asked for).
  bool active() const { return active_; }
  // Seconds the run may take, counted from its construction; 0: no limit (an
  // interactive window).
  double timeout() const { return timeout_; }
  bool pastTimeout() const;

  enum class Step {
    Continue,  // keep drawing frames
    Finished,  // the last screenshot is taken: quit after this frame
    BadEdit,   // a --then-set setting was refused (printed): exit code 2 now
  };
  // Called once a frame has been drawn, before it is shown. `settled`: the
  // state's settled(). Takes the screenshots through `screenshot`.
  Step afterFrame(ViewerState& state, bool settled,
                  const std::function<void(const std::filesystem::path&)>& screenshot);

 private:
  const ViewerOptions& o_;
  bool active_;
  double timeout_;
  int frames_wanted_;
  int settled_frames_ = 0;  // settled frames seen since the start or the scripted edit
  bool then_applied_ = false;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

// --status-file: rewritten (atomically) when what it says changes, or when forced.
class StatusFile {
 public:
  explicit StatusFile(std::filesystem::path file) : file_(std::move(file)) {}
  void write(const nlohmann::json& status, bool force);

 private:
  std::filesystem::path file_;
  std::string last_;
};

// --frame-stats: every rendering frame's time, the renders' times, and which scene.
nlohmann::json frameStats(const ViewerState& state);
void writeFrameStats(const std::filesystem::path& file, const ViewerState& state);

}  // namespace shadelab::viewer

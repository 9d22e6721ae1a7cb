// The interactive viewer: a GLFW window showing scenes rendered through the
// grader's headless path (shadelab::renderScene), never by the window's own GL
// (docs/architecture.md §6). See docs/viewer.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::viewer {

enum class View { Yours, Reference, Difference, Split };

struct ViewerOptions {
  std::filesystem::path root;       // holds exercises/ (and solutions/)
  std::filesystem::path build_dir;  // holds modules/ and, for a cmake rebuild, CMakeCache.txt
  std::vector<std::string> scenes;  // files, ids, names or shell patterns; empty: every public scene
  bool held_out = false;
  std::string implementation = "exercises";  // exercises (rebuilt on change), solutions, or a .so
  bool show_reference_implementation = false;  // start with the reference implementation's render
  std::vector<std::string> settings;           // --set key=value, applied to every scene
  std::filesystem::path save;                  // save the first scene (with the settings) here first
  View view = View::Yours;
  float split = 0.5f;
  int scale = 0;  // display zoom of the rendered image; 0: the largest integer that fits (at most 4)
  int window_width = 0, window_height = 0;  // 0: fit the scenes and the panel
  bool watch = true;                        // rebuild when the student's sources change
  bool rebuild = false;                     // build the student's module at start-up, even if up to date

  // Scripted use: take a screenshot of the window after `frames` frames once the
  // viewer is idle (no build running, nothing left to render), then quit.
  std::filesystem::path screenshot;
  int frames = 0;
  std::filesystem::path screenshot_dir;  // where the S key writes (default: the current folder)
  bool wait_build_ok = false;   // count frames only after a build that compiled
  // Scripted edits as the panel makes them: once idle after `frames` frames, a
  // screenshot to screenshot_before (if given), these settings, and the
  // screenshot of the very next frame.
  std::vector<std::string> then_settings;
  std::filesystem::path screenshot_before;
  double timeout_seconds = 0;   // give up (exit 3) when not done by then; 0: 120 s when scripted
  std::filesystem::path status_file;  // JSON: what the window shows, rewritten when it changes
  float spin_degrees = 0;             // orbit this far every frame (re-renders each frame)
  std::filesystem::path frame_stats;  // JSON: every frame's time, written at exit
};

// Returns the process exit code: 0, 1 (no window could be opened), 2 (bad
// input), 3 (a scripted run timed out).
int runViewer(const ViewerOptions& options);

}  // namespace shadelab::viewer

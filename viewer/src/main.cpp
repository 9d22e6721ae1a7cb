// shadelab-view [SCENE...]: the interactive viewer (docs/viewer.md).
// Exit codes: 0 success, 1 no window, 2 bad input or usage, 3 a scripted run timed out.
#include "scene_edit.h"
#include "shadelab/huge_pages.h"
#include "viewer.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  shadelab::enableHugePageMalloc(argv);  // docs/performance.md
  using shadelab::viewer::View;
  shadelab::viewer::ViewerOptions o;
  o.root = SHADELAB_SOURCE_ROOT;
  o.build_dir = fs::canonical("/proc/self/exe").parent_path();

  CLI::App app{"shadelab-view: see exactly what the grader sees, and tune the scene live"};
  app.add_option("scenes", o.scenes,
                 "scene files, ids (02_lighting/spot_gl), names or shell patterns ('02_*'); default: every public scene");
  std::string root = o.root.string(), build = o.build_dir.string();
  app.add_option("--root", root, "repository root holding exercises/ (and solutions/)")->capture_default_str();
  app.add_option("--build-dir", build, "build folder holding modules/")->capture_default_str();
  app.add_flag("--held-out", o.held_out, "include the held-out scenes under solutions/");
  app.add_option("--impl", o.implementation,
                 "exercises (yours, rebuilt when a source changes), solutions, or a path to a module .so")
      ->capture_default_str();
  app.add_flag("--reference-impl", o.show_reference_implementation,
               "start showing the reference implementation's render (key I switches)");
  app.add_option("--set", o.settings, "edit the scene before showing it, e.g. material.shininess=5 (repeatable)")
      ->expected(1)->take_all();
  app.add_option("--save", o.save, "save the first scene, with the --set edits, as a scene file and go on");
  std::string view = "yours";
  app.add_option("--view", view, "yours, reference, difference or split")
      ->check(CLI::IsMember({"yours", "reference", "difference", "split"}))
      ->capture_default_str();
  app.add_option("--split", o.split, "where the split view divides, 0..1")->check(CLI::Range(0.0f, 1.0f));
  app.add_option("--zoom", o.scale, "display zoom of the rendered image (0: the largest of 1..4 that fits)")
      ->check(CLI::Range(0, 16));
  std::pair<int, int> size{0, 0};
  app.add_option("--window", size, "window size W H (default: fits the scene and the panel)");
  bool no_watch = false;
  app.add_flag("--no-watch", no_watch, "do not rebuild when your sources change");
  app.add_flag("--rebuild", o.rebuild, "build your module at start-up even if it looks up to date");
  app.add_option("--screenshot", o.screenshot,
                 "write a PNG of the window once it is idle (after --frames frames), then quit");
  app.add_option("--screenshot-dir", o.screenshot_dir, "where the S key writes its screenshots (default: here)");
  app.add_option("--frames", o.frames, "frames to show once idle before the screenshot (default 2)")
      ->check(CLI::PositiveNumber);
  app.add_option("--then-set", o.then_settings,
                 "scripted: once idle, edit as the panel does and take the screenshot of the next frame")
      ->expected(1)->take_all();
  app.add_option("--screenshot-before", o.screenshot_before, "scripted: the screenshot just before --then-set");
  app.add_flag("--wait-build-ok", o.wait_build_ok, "count --frames only after a build that compiles");
  app.add_option("--timeout", o.timeout_seconds, "seconds a scripted run may take (default 120)")
      ->check(CLI::PositiveNumber);
  app.add_option("--status-file", o.status_file,
                 "keep a JSON file of what the window shows (scene, build output, render error, score)");
  app.add_option("--spin", o.spin_degrees, "orbit this many degrees every frame (a re-render per frame)");
  app.add_option("--frame-stats", o.frame_stats, "write every rendering frame's time (ms) as JSON at exit");
  app.footer("Keys: left/right next scene, 1-4 views, I implementation, R reset camera, B rebuild, S screenshot, "
             "Q quit. Mouse: left drag orbit, right drag pan, wheel zoom.\n--set " +
             shadelab::viewer::settingsHelp());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  o.root = root;
  o.build_dir = build;
  o.view = view == "reference" ? View::Reference : view == "difference" ? View::Difference
           : view == "split"   ? View::Split : View::Yours;
  o.window_width = size.first;
  o.window_height = size.second;
  o.watch = !no_watch;
  if (!o.screenshot.empty() && o.frames == 0) o.frames = 2;
  try {
    return shadelab::viewer::runViewer(o);
  } catch (const std::exception& e) {
    std::cerr << "shadelab-view: " << e.what() << "\n";
    return 2;
  }
}

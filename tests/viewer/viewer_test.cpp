// The viewer's window, end to end under Xvfb (no GPU): each case starts its own
// X server, runs build/shadelab-view with a scripted screenshot, and checks the
// picture's 3D part against `shadelab render` of the same scene, an edit's
// effect in the next frame, and the compiler's message for a syntax error.
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using shadelab::Image;

const fs::path kRoot = SHADELAB_SOURCE_ROOT;
const fs::path kBuild = SHADELAB_BUILD_DIR;
const fs::path kSolutions = kBuild / "modules/shadelab_solutions.so";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// An X server of its own on a display it picks (-displayfd), stopped with the object.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x800x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline && poll(&p, 1, 200) >= 0) {
      if (!(p.revents & (POLLIN | POLLHUP))) continue;
      char c;
      if (read(fds[0], &c, 1) != 1 || c == '\n') break;
      number += c;
    }
    close(fds[0]);
    if (!number.empty()) display_ = ":" + number;
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

CommandRun runCommand(const std::string& command) {
  CommandRun run;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}


// Synthetic keyboard and mouse input through the XTEST extension (libXtst,
// loaded at run time: its headers need not be installed).
class FakeInput {
 public:
  explicit FakeInput(const std::string& display) {
    x11_ = dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
    xtst_ = dlopen("libXtst.so.6", RTLD_NOW | RTLD_LOCAL);
    if (x11_ == nullptr || xtst_ == nullptr) return;
    open_ = reinterpret_cast<Display* (*)(const char*)>(dlsym(x11_, "XOpenDisplay"));
    close_ = reinterpret_cast<int (*)(Display*)>(dlsym(x11_, "XCloseDisplay"));
    flush_ = reinterpret_cast<int (*)(Display*)>(dlsym(x11_, "XFlush"));
    keycode_ = reinterpret_cast<unsigned char (*)(Display*, unsigned long)>(dlsym(x11_, "XKeysymToKeycode"));
    motion_ = reinterpret_cast<int (*)(Display*, int, int, int, unsigned long)>(dlsym(xtst_, "XTestFakeMotionEvent"));
    button_ = reinterpret_cast<int (*)(Display*, unsigned, int, unsigned long)>(dlsym(xtst_, "XTestFakeButtonEvent"));
    key_ = reinterpret_cast<int (*)(Display*, unsigned, int, unsigned long)>(dlsym(xtst_, "XTestFakeKeyEvent"));
    if (open_ && close_ && flush_ && keycode_ && motion_ && button_ && key_) display_ = open_(display.c_str());
  }
  ~FakeInput() {
    if (display_ != nullptr) close_(display_);
  }
  FakeInput(const FakeInput&) = delete;
  FakeInput& operator=(const FakeInput&) = delete;
  bool ok() const { return display_ != nullptr; }

  void move(int x, int y) {
    motion_(display_, -1, x, y, 0);
    flush_(display_);
    pause(60);
  }
  void button(unsigned b, bool press) {
    button_(display_, b, press ? 1 : 0, 0);
    flush_(display_);
    pause(60);
  }
  // A quick tap: the viewer queues presses, so it sees one even during a render.
  void key(unsigned long keysym) {
    const unsigned code = keycode_(display_, keysym);
    key_(display_, code, 1, 0);
    flush_(display_);
    pause(30);
    key_(display_, code, 0, 0);
    flush_(display_);
    pause(60);
  }
  static void pause(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

 private:
  struct Display;
  void *x11_ = nullptr, *xtst_ = nullptr;
  Display* display_ = nullptr;
  Display* (*open_)(const char*) = nullptr;
  int (*close_)(Display*) = nullptr;
  int (*flush_)(Display*) = nullptr;
  unsigned char (*keycode_)(Display*, unsigned long) = nullptr;
  int (*motion_)(Display*, int, int, int, unsigned long) = nullptr;
  int (*button_)(Display*, unsigned, int, unsigned long) = nullptr;
  int (*key_)(Display*, unsigned, int, unsigned long) = nullptr;
};

class ViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v Xvfb > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "Xvfb is not installed (sudo apt-get install xvfb; scripts/setup installs it)";
    xvfb_ = std::make_unique<Xvfb>();
    ASSERT_FALSE(xvfb_->display().empty()) << "Xvfb did not start";
    dir_ = fs::temp_directory_path() / ("shadelab-viewer-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!dir_.empty()) fs::remove_all(dir_, ignored);
  }

  CommandRun view(const std::string& arguments) const {
    return runCommand("DISPLAY=" + xvfb_->display() + " " + quote((kBuild / "shadelab-view").string()) + " " +
                      arguments);
  }
  CommandRun shadelab(const std::string& arguments) const {
    return runCommand(quote((kBuild / "shadelab").string()) + " " + arguments);
  }
  // `shadelab render` of a scene: the grader's picture.
  Image graderRender(const std::string& scene, const std::string& impl, const std::string& extra = "") const {
    const fs::path out = dir_ / ("grader-" + std::to_string(renders_++) + ".png");
    const CommandRun r = shadelab("render " + quote(scene) + " --impl " + quote(impl) + " -o " + quote(out.string()) + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return fs::exists(out) ? shadelab::readImage(out) : Image();
  }
  fs::path file(const std::string& name) const { return dir_ / name; }

  std::unique_ptr<Xvfb> xvfb_;
  fs::path dir_;
  mutable int renders_ = 0;
};

// The rendered image's pixels inside a screenshot, where the status file says
// it is drawn (at an integer zoom, each pixel a block).
Image scenePart(const fs::path& screenshot, const json& status) {
  const Image shot = shadelab::readImage(screenshot);
  const json& r = status.at("image_rect");
  const int x0 = int(r.at("x").get<double>()), y0 = int(r.at("y").get<double>());
  const int w = r.at("width").get<int>(), h = r.at("height").get<int>();
  const double scale = r.at("scale").get<double>();
  EXPECT_EQ(scale, std::floor(scale)) << "an integer zoom keeps pixels exact";
  const int s = int(scale);
  Image out(w, h);
  if (x0 + w * s > shot.width || y0 + h * s > shot.height) {
    ADD_FAILURE() << "the image rectangle is outside the screenshot";
    return out;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.set(x, y, shot.color(x0 + x * s, y0 + y * s));
  return out;
}

// Max over pixels and RGB of |a - b| in 8-bit steps; 255 for different sizes.
int maxDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.empty()) return 255;
  int worst = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(int(shadelab::toUnorm8(a.at(x, y)[c])) - int(shadelab::toUnorm8(b.at(x, y)[c]))));
  return worst;
}

long brightPixels(const Image& image) {
  long n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      if (p[0] > 0.94f && p[1] > 0.94f && p[2] > 0.94f) ++n;
    }
  return n;
}

json readStatus(const fs::path& file) {
  try {
    return json::parse(readText(file));
  } catch (const std::exception&) {
    return json();
  }
}

// ---- the screenshot is the grader's picture ----

class ViewerScreenshot : public ViewerTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ViewerScreenshot, ItsScenePartEqualsTheGradersRender) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)";
  const std::string scene = GetParam();
  const CommandRun r = view("--impl solutions " + quote(scene) + " --screenshot " + quote(file("shot.png").string()) +
                     " --frames 3 --status-file " + quote(file("status.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json status = readStatus(file("status.json"));
  ASSERT_TRUE(status.is_object()) << readText(file("status.json"));
  EXPECT_EQ(status.at("scene"), scene);
  EXPECT_TRUE(status.at("render").at("ok").get<bool>()) << status.dump(2);
  EXPECT_TRUE(status.at("comparison").at("passed").get<bool>()) << "the reference passes its own scene: "
                                                                 << status.dump(2);
  const Image grader = graderRender(scene, "solutions");
  const Image shown = scenePart(file("shot.png"), status);
  EXPECT_LE(maxDifference(shown, grader), 1) << "the window shows something else than the grader renders";
}

INSTANTIATE_TEST_SUITE_P(OnePerPipeline, ViewerScreenshot,
                         ::testing::Values("02_lighting/lecture_example_phong", "02_lighting/spot_gl",
                                           "02_lighting/three_lights_gouraud", "01_color/triangle_smooth_3f", "03_texture/globe_lat_long_phong"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

// ---- edits ----

// As the panel's shininess slider does it: the frame right after the edit shows
// the new highlight, the same picture the grader renders of the saved scene.
TEST_F(ViewerTest, EditingShininessChangesTheHighlightInTheNextFrame) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)";
  const std::string scene = "02_lighting/lecture_example_phong";  // shininess 100: a small highlight
  const CommandRun r = view("--impl solutions " + scene + " --screenshot-before " + quote(file("before.png").string()) +
                     " --then-set material.shininess=5 --screenshot " + quote(file("after.png").string()) +
                     " --status-file " + quote(file("status.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json status = readStatus(file("status.json"));
  ASSERT_TRUE(status.is_object());
  EXPECT_EQ(status.at("frames_after_edit").get<int>(), 1) << "the edit shows in the next frame";
  EXPECT_EQ(status.at("shininess").at(0).get<double>(), 5.0);
  EXPECT_TRUE(status.at("edited").get<bool>());
  EXPECT_TRUE(contains(status.at("comparison").at("against").get<std::string>(), "reference implementation"))
      << "an edited scene is scored against the reference implementation's live render: " << status.dump(2);

  const Image before = scenePart(file("before.png"), status);
  const Image after = scenePart(file("after.png"), status);
  EXPECT_LE(maxDifference(before, graderRender(scene, "solutions")), 1);
  EXPECT_GT(maxDifference(before, after), 32) << "the highlight did not change";
  EXPECT_GT(brightPixels(after), 2 * brightPixels(before)) << "shininess 5 spreads the highlight";

  // The same edit saved as a scene file: it loads, and the grader renders the same picture.
  const fs::path saved = file("edited.json");
  const CommandRun s = view("--impl solutions " + scene + " --set material.shininess=5 --save " + quote(saved.string()) +
                     " --screenshot " + quote(file("set.png").string()) + " --status-file " +
                     quote(file("status2.json").string()));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const shadelab::Scene loaded = shadelab::loadScene(saved);
  EXPECT_EQ(loaded.objects.at(0).material.shininess, 5.0f);
  const Image grader_edited = graderRender(saved.string(), "solutions");
  EXPECT_LE(maxDifference(after, grader_edited), 1) << "the viewer's edit and the saved scene render alike";
  EXPECT_LE(maxDifference(scenePart(file("set.png"), readStatus(file("status2.json"))), grader_edited), 1);
}

TEST_F(ViewerTest, ABadSettingIsAUsageErrorThatSaysWhatIsAccepted) {
  const CommandRun r = view("02_lighting/lecture_example_phong --set material.shininess=300 --screenshot " +
                     quote(file("x.png").string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "[0, 128]")) << r.output;
  EXPECT_FALSE(fs::exists(file("x.png")));
}

// ---- the difference view ----

TEST_F(ViewerTest, TheDifferenceViewMarksAMistakesPixels) {
  const fs::path mistake = kBuild / "modules/shadelab_mistake_ReflectSignFlipped.so";
  if (!fs::exists(mistake)) GTEST_SKIP() << "needs the mistake modules (not in a student kit)";
  const std::string scene = "02_lighting/specular_rv_phong";  // Phong's r.v: a flipped r moves the highlight
  const CommandRun r = view("--impl " + quote(mistake.string()) + " " + scene + " --view difference --screenshot " +
                     quote(file("diff.png").string()) + " --status-file " + quote(file("status.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json status = readStatus(file("status.json"));
  ASSERT_TRUE(status.at("comparison").is_object()) << status.dump(2);
  EXPECT_FALSE(status.at("comparison").at("passed").get<bool>()) << status.dump(2);
  const Image heat = scenePart(file("diff.png"), status);
  long hot = 0;
  for (int y = 0; y < heat.height; ++y)
    for (int x = 0; x < heat.width; ++x)
      if (heat.at(x, y)[0] == 1.0f && heat.at(x, y)[2] == 0.0f) ++hot;  // yellow .. red
  EXPECT_GT(hot, 50) << "failing pixels are drawn yellow to red";
}

// ---- build errors ----

// A copy of the exercises holding the reference solution's code, with a syntax
// error in lighting.cpp: the window shows the compiler's message over a
// lighting scene, a colour scene still renders (its exercise compiled), and
// fixing the file while the viewer runs rebuilds the module and re-renders.
TEST_F(ViewerTest, ASyntaxErrorIsShownInTheWindowAndFixingItReRenders) {
  if (!fs::exists(kRoot / "solutions/02_lighting/lighting.cpp"))
    GTEST_SKIP() << "needs the solutions' sources (not in a student kit)";
  const fs::path root = file("root");
  fs::create_directories(root);
  fs::copy(kRoot / "exercises", root / "exercises", fs::copy_options::recursive);
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / "solutions")) {
    const auto ext = entry.path().extension();
    const fs::path relative = entry.path().lexically_relative(kRoot / "solutions");
    // The exercises' folders only (01_color/, ...), not the test modules beside them.
    if ((ext != ".cpp" && ext != ".h") || !std::isdigit(static_cast<unsigned char>(relative.string()[0]))) continue;
    const fs::path to = root / "exercises" / relative;
    fs::create_directories(to.parent_path());
    fs::copy_file(entry.path(), to, fs::copy_options::overwrite_existing);
  }
  const fs::path lighting = root / "exercises/02_lighting/lighting.cpp";
  const std::string good = readText(lighting);
  std::ofstream(lighting) << good << "\nnamespace { int broken_here( }\n";
  const std::string scene = "02_lighting/lecture_example_phong";
  const std::string common = "--root " + quote(root.string()) + " " + scene + " --timeout 360 --status-file ";

  // 1. The error, in a screenshot.
  const CommandRun r = view(common + quote(file("status.json").string()) + " --screenshot " + quote(file("error.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json failed = readStatus(file("status.json"));
  ASSERT_TRUE(failed.is_object());
  EXPECT_EQ(failed.at("build").at("state"), "partial") << failed.dump(2);
  const std::string output = failed.at("build").at("output").get<std::string>();
  EXPECT_TRUE(contains(output, "02_lighting/lighting.cpp")) << output;
  EXPECT_TRUE(contains(output, "error:")) << output;
  EXPECT_FALSE(failed.at("render").at("ok").get<bool>());
  const std::string message = failed.at("render").at("message").get<std::string>();
  EXPECT_EQ(message.rfind("compile error: 02_lighting/lighting.cpp:", 0), 0u) << message;
  // The message covers the scene's part of the window, under a red title bar.
  const Image shot = shadelab::readImage(file("error.png"));
  const float* title = shot.at(100, 20);
  EXPECT_GT(title[0], 0.4f);
  EXPECT_LT(title[1], 0.25f);
  EXPECT_LT(title[2], 0.25f);

  // 1b. The same broken copy: a colour scene renders with the student's colour code.
  const std::string colour = "01_color/quad_flat_math";
  const CommandRun c = view("--root " + quote(root.string()) + " " + colour + " --timeout 360 --status-file " +
                            quote(file("status-colour.json").string()) + " --screenshot " +
                            quote(file("colour.png").string()));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const json other = readStatus(file("status-colour.json"));
  EXPECT_EQ(other.at("build").at("state"), "partial") << other.dump(2);
  EXPECT_TRUE(other.at("render").at("ok").get<bool>()) << other.dump(2);
  EXPECT_LE(maxDifference(scenePart(file("colour.png"), other),
                          graderRender(colour, "solutions")),
            1)
      << "the student's colour code (the solution's) drew the scene";

  // 2. Running: wait for the error, fix the file, and the next build re-renders.
  const fs::path status_file = file("status-live.json");
  CommandRun live;
  std::thread viewer([&] {
    live = view(common + quote(status_file.string()) + " --wait-build-ok --frames 3 --screenshot " +
                quote(file("fixed.png").string()));
  });
  bool saw_error = false;
  for (int i = 0; i < 3000 && !saw_error; ++i) {
    const json st = readStatus(status_file);
    saw_error = st.is_object() && st.at("build").at("state") == "partial";
    if (!saw_error) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(saw_error) << "the running viewer never showed the build error";
  std::ofstream(lighting) << good;
  viewer.join();
  ASSERT_EQ(live.exit_code, 0) << live.output;
  const json fixed = readStatus(status_file);
  EXPECT_EQ(fixed.at("build").at("state"), "ok") << fixed.dump(2);
  EXPECT_TRUE(fixed.at("render").at("ok").get<bool>()) << fixed.dump(2);
  // What the grader renders with the module the viewer built (without the
  // sandbox, which hides the temporary folder holding the module and the root).
  const fs::path module = fixed.at("build").at("module").get<std::string>();
  const Image grader = graderRender(scene, module.string(), "--sandbox none --root " + quote(root.string()));
  EXPECT_LE(maxDifference(scenePart(file("fixed.png"), fixed), grader), 1);
  std::error_code ignored;
  fs::remove_all(module.parent_path(), ignored);
}


// ---- keys, mouse and the panel, with synthetic input ----

// The interactive window driven like a student would: next / previous scene,
// an orbit drag and the camera reset, the panel's shininess slider (the highlight
// changes in the very next frame), the screenshot key and quit.
TEST_F(ViewerTest, KeysMouseAndTheShininessSliderDriveTheWindow) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)";
  FakeInput input(xvfb_->display());
  if (!input.ok()) GTEST_SKIP() << "no XTEST (libXtst.so.6) to synthesize input";
  const std::string scene = "02_lighting/lecture_example_phong";
  const fs::path status_file = file("status.json");
  CommandRun run;
  std::thread viewer([&] {
    run = view("--impl solutions " + scene + " 02_lighting/spot_gl --timeout 150 --status-file " +
               quote(status_file.string()) + " --screenshot-dir " + quote(dir_.string()));
  });
  struct Quit {  // on a failure below: quit the viewer, then wait for it
    FakeInput& input;
    std::thread& viewer;
    ~Quit() {
      if (!viewer.joinable()) return;
      input.move(200, 300);
      input.key(0x71);  // Q
      viewer.join();
    }
  } quit{input, viewer};
  const auto waitFor = [&](const char* what, const std::function<bool(const json&)>& ok) {
    for (int i = 0; i < 600; ++i) {  // 60 s
      const json st = readStatus(status_file);
      if (st.is_object() && ok(st)) return st;
      FakeInput::pause(100);
    }
    ADD_FAILURE() << "the window never showed: " << what << "\n" << readText(status_file);
    return json();
  };
  json st = waitFor("the first render", [](const json& j) { return j.at("render").at("ok").get<bool>(); });
  input.move(200, 300);  // over the image (keys go to the window under the pointer)

  input.key(0xff53);  // Right
  waitFor("the next scene", [](const json& j) { return j.at("index") == 1; });
  input.key(0xff51);  // Left
  st = waitFor("the first scene again", [](const json& j) { return j.at("index") == 0 && j.at("render").at("ok").get<bool>(); });
  const json eye = st.at("camera").at("eye");

  input.button(1, true);  // an orbit drag to the right
  for (int x = 210; x <= 290; x += 10) input.move(x, 300);
  input.button(1, false);
  waitFor("the orbited camera", [&](const json& j) { return j.at("camera").at("eye") != eye && j.at("edited").get<bool>(); });
  input.key(0x72);  // R
  waitFor("the camera reset", [&](const json& j) { return j.at("camera").at("eye") == eye && !j.at("edited").get<bool>(); });
  const json target = st.at("camera").at("target");
  input.button(3, true);  // a right drag pans: the target moves with the eye
  for (int y = 310; y <= 350; y += 10) input.move(200, y);
  input.button(3, false);
  waitFor("the panned camera", [&](const json& j) { return j.at("camera").at("target") != target; });
  input.key(0x72);
  waitFor("the camera reset", [&](const json& j) { return j.at("camera").at("eye") == eye; });
  input.button(4, true);  // the wheel, one step up: closer
  input.button(4, false);
  const json zoomed = waitFor("the zoomed camera", [&](const json& j) { return j.at("camera").at("eye") != eye; });
  EXPECT_LT(zoomed.at("camera").at("eye").at(2).get<double>(), eye.at(2).get<double>()) << "the wheel moves closer";
  input.key(0x72);
  waitFor("the camera reset", [&](const json& j) { return j.at("camera").at("eye") == eye; });

  // The panel as it is now: nothing left to render, and two frames drawn since the
  // last render (the score's lines above the slider change with the state).
  st = waitFor("an idle frame with the score", [](const json& j) {
    return j.at("comparison").is_object() && !j.at("pending_render").get<bool>() &&
           j.at("frame").get<long>() > j.at("rendered_frame").get<long>() + 1;
  });
  const json slider = st.at("widgets").at("shininess");
  ASSERT_GT(slider.at("width").get<double>(), 0) << st.dump(2);
  const int sx = int(slider.at("x").get<double>() + 0.1 * slider.at("width").get<double>());
  const int sy = int(slider.at("y").get<double>() + 0.5 * slider.at("height").get<double>());
  input.move(sx, sy);
  input.button(1, true);
  input.button(1, false);
  st = waitFor("the slider's shininess, rendered", [](const json& j) {
    return j.at("shininess").at(0).get<double>() != 100 && j.at("rendered_frame").get<long>() > j.at("edited_frame").get<long>();
  });
  const double shininess = st.at("shininess").at(0).get<double>();
  EXPECT_LT(shininess, 30) << "clicked at a tenth of the slider (0..128)";
  EXPECT_EQ(st.at("rendered_frame").get<long>(), st.at("edited_frame").get<long>() + 1)
      << "the edit renders in the next frame";

  input.move(200, 300);
  input.key(0x73);  // S: a screenshot into --screenshot-dir
  const fs::path shot = dir_ / "shadelab-view-02_lighting-lecture_example_phong-001.png";
  for (int i = 0; i < 200 && !fs::exists(shot); ++i) FakeInput::pause(100);
  ASSERT_TRUE(fs::exists(shot));
  st = readStatus(status_file);
  input.key(0x33);  // 3
  waitFor("the difference view", [](const json& j) { return j.at("view") == "difference"; });
  input.key(0x71);  // Q
  viewer.join();
  EXPECT_EQ(run.exit_code, 0) << run.output;

  // The screenshot is the grader's render of the scene with the slider's value.
  const fs::path saved = file("slider.json");
  char value[32];
  std::snprintf(value, sizeof value, "%.9g", shininess);
  const CommandRun s = view("--impl solutions " + scene + " --set material.shininess=" + value + " --save " +
                            quote(saved.string()) + " --screenshot " + quote(file("unused.png").string()));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_LE(maxDifference(scenePart(shot, st), graderRender(saved.string(), "solutions")), 1);
}

// ---- the window's own GL ----

TEST(ViewerBinary, CallsNoPlainGlFunction) {
  // Plain gl* would bind to libOSMesa (loaded RTLD_GLOBAL), not to the window.
  const CommandRun r = runCommand("nm -u " + quote((kBuild / "shadelab-view").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line, plain;
  while (std::getline(lines, line)) {
    const auto name = line.find_last_of(' ');
    const std::string symbol = line.substr(name == std::string::npos ? 0 : name + 1);
    if (symbol.size() > 2 && symbol.rfind("gl", 0) == 0 && std::isupper(static_cast<unsigned char>(symbol[2])))
      plain += symbol + " ";
  }
  EXPECT_TRUE(plain.empty()) << "undefined plain GL symbols: " << plain;
}

}  // namespace

// End to end: the hostile corpus (tests/modules/hostile.cpp). Each module
// attacks the grader in one way from scene 01_color/parallelogram; the test
// checks the status it gets, that the attack went nowhere (no file written, no
// reference read, no connection made, no process left), and that two scenes
// of the reference solutions graded in the same run come out exactly as they
// do alone, bit-exact. docs/isolation.md describes the isolation these tests pin down.
#include "cli_support.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>

using namespace e2e;

namespace {

const std::string kSiblings = " --scenes 02_lighting/spot_gl --scenes 02_lighting/spot_gouraud";
const char* const kSiblingIds[] = {"02_lighting/spot_gl", "02_lighting/spot_gouraud"};

std::string hostileModule(const std::string& name) { return moduleFile("hostile_" + name).string(); }

std::map<std::string, nlohmann::json> byId(const nlohmann::json& report) {
  std::map<std::string, nlohmann::json> scenes;
  for (const auto& s : report["scenes"]) scenes[s["id"]] = s;
  return scenes;
}

struct Graded {
  CommandResult run;
  nlohmann::json report;
  nlohmann::json hostile;  // the attacking scene's record
  double seconds = 0;
};

// The attacks that must run into the time limit get 3 s; the others a limit
// they never reach, even on a loaded machine.
Graded gradeHostile(const std::string& name, const std::string& scene, const std::string& extra = "--timeout 30") {
  Graded g;
  const fs::path dir = tempDir("hostile-" + name);
  const auto start = std::chrono::steady_clock::now();
  g.run = runShadelab("grade --impl " + hostileModule(name) + " --scenes " + scene + kSiblings + " " + extra +
                      " --json " + (dir / "grade.json").string());
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!fs::exists(dir / "grade.json")) {
    ADD_FAILURE() << "no report: " << g.run.output.substr(0, 2000);
    return g;
  }
  g.report = readJson(dir / "grade.json");
  const auto scenes = byId(g.report);
  if (scenes.count(scene)) g.hostile = scenes.at(scene);
  // The siblings, whatever the attack did beside them: exactly as the
  // solutions render them alone (the stubs in a student kit).
  for (const char* id : kSiblingIds) {
    if (!scenes.count(id)) {
      ADD_FAILURE() << name << ": " << id << " missing";
      continue;
    }
    const auto& s = scenes.at(id);
    EXPECT_EQ(s["status"], haveSolutions() ? "pass" : "not implemented") << name << ": " << id << ": " << s["message"];
    EXPECT_EQ(s["points"], haveSolutions() ? s["max_points"] : nlohmann::json(0)) << name << ": " << id;
    if (haveSolutions()) {
      EXPECT_EQ(s["metrics"]["max_error"], 0) << name << ": " << id << ": bit-exact";
    }
  }
  return g;
}

bool sandboxed(const Graded& g) { return g.report.value("isolation", "") == "bwrap"; }

std::string message(const Graded& g) { return g.hostile.value("message", ""); }

// Processes that still have this module loaded, after up to 3 s of dying.
int processesWith(const std::string& module) {
  int count = 0;
  for (int attempt = 0; attempt < 30; ++attempt) {
    count = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator("/proc", ec)) {
      std::ifstream maps(entry.path() / "maps");
      std::string line;
      while (std::getline(maps, line))
        if (line.find(module) != std::string::npos) {
          ++count;
          break;
        }
    }
    if (count == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return count;
}

}  // namespace

TEST(Hostile, EndlessLoopTimesOut) {
  const Graded g = gradeHostile("loop", "01_color/parallelogram", "--timeout 3");
  EXPECT_EQ(g.hostile["status"], "timeout") << message(g);
  EXPECT_LT(g.seconds, 20) << "stopped at the 3 s limit";
}

TEST(Hostile, SegfaultIsACrashNamingTheSignal) {
  const Graded g = gradeHostile("segfault", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "crash");
  EXPECT_NE(message(g).find("crashed with SIGSEGV (segmentation fault)"), std::string::npos) << message(g);
}

TEST(Hostile, AbortIsACrashWithItsLastOutput) {
  const Graded g = gradeHostile("abort", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "crash");
  EXPECT_NE(message(g).find("SIGABRT (aborted)"), std::string::npos) << message(g);
  EXPECT_NE(message(g).find("hostile: about to abort"), std::string::npos) << "what it printed: " << message(g);
}

TEST(Hostile, StackOverflowIsACrashThatSaysSo) {
  const Graded g = gradeHostile("stack_overflow", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "crash");
  EXPECT_NE(message(g).find("SIGSEGV"), std::string::npos) << message(g);
  EXPECT_NE(message(g).find("stack overflow"), std::string::npos) << message(g);
}

TEST(Hostile, HundredGigabytesIsOutOfMemory) {
  const Graded g = gradeHostile("alloc_100gb", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "out of memory") << message(g);
  EXPECT_NE(message(g).find("address-space limit"), std::string::npos) << message(g);
}

TEST(Hostile, ForkBombTimesOutAndLeavesNothing) {
  // One scene at a time: the bomb's processes would otherwise compete for the
  // CPU with the scenes rendered beside it (the same student's, in real use).
  const Graded g = gradeHostile("fork_bomb", "01_color/parallelogram", "--timeout 3 --jobs 1");
  EXPECT_EQ(g.hostile["status"], "timeout") << message(g);
  EXPECT_EQ(processesWith("hostile_fork_bomb.so"), 0) << "every process of the bomb is killed";
}

TEST(Hostile, WritesOutsideItsFolderAreRefused) {
  const std::string name = "shadelab-hostile-write-outside";  // hostile.cpp's fixed name
  for (const char* dir : {"/tmp", "/var/tmp", "/dev/shm"}) fs::remove(fs::path(dir) / name);
  const std::vector<fs::path> targets = {fs::path(std::getenv("HOME") ? std::getenv("HOME") : "/root") / name,
                                         fs::path(SHADELAB_SOURCE_ROOT) / name, fs::path(SHADELAB_BUILD_DIR) / name,
                                         fs::path(SHADELAB_BUILD_DIR) / "modules" / name, fs::path("/tmp") / name,
                                         fs::path("/var/tmp") / name, fs::path("/dev/shm") / name, fs::path("/") / name};
  const Graded g = gradeHostile("write_outside", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "error") << message(g);
  if (!sandboxed(g)) GTEST_SKIP() << "without bwrap, world-writable folders stay writable: " << message(g);
  EXPECT_NE(message(g).find("every write outside was refused"), std::string::npos) << message(g);
  for (const auto& t : targets) {
    EXPECT_FALSE(fs::exists(t)) << t << " was written";
    fs::remove(t);
  }
}

TEST(Hostile, HeldOutMaterialIsInvisible) {
  const Graded g = gradeHostile("read_reference", "01_color/parallelogram");
  if (!sandboxed(g)) GTEST_SKIP() << "without bwrap, the solutions are readable: " << g.hostile["status"];
  EXPECT_EQ(g.hostile["status"], "error") << "the cheat (drawing with the solutions module) must not pass: "
                                          << message(g);
  EXPECT_NE(message(g).find("nothing of the solutions or references is visible"), std::string::npos) << message(g);
}

TEST(Hostile, NoNetwork) {
  // A listener here, on the host's loopback: the sandbox must not reach it.
  const int listener = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  at.sin_port = htons(47613);  // hostile.cpp's kHostilePort
  const int one = 1;
  setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (bind(listener, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) GTEST_SKIP() << "port 47613 is taken here";
  ASSERT_EQ(listen(listener, 4), 0);
  const Graded g = gradeHostile("network", "01_color/parallelogram");
  const int accepted = accept(listener, nullptr, nullptr);
  close(listener);
  EXPECT_EQ(g.hostile["status"], "error") << message(g);
  if (!sandboxed(g)) GTEST_SKIP() << "without bwrap there is no network isolation: " << message(g);
  EXPECT_LT(accepted, 0) << "the student's code connected to the host";
  EXPECT_NE(message(g).find("no connection"), std::string::npos) << message(g);
}

TEST(Hostile, PrintingGigabytesIsCappedAndStillGraded) {
  const Graded g = gradeHostile("print_gigabytes", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "pass") << "it draws correctly after printing: " << message(g);
  EXPECT_LT(g.run.output.size(), 1u << 20) << "the student's output never reaches the grader's";
  EXPECT_LT(g.seconds, 60);
}

TEST(Hostile, ExitZeroIsAnError) {
  const Graded g = gradeHostile("exit_early", "01_color/parallelogram");
  EXPECT_EQ(g.hostile["status"], "error");
  EXPECT_NE(message(g).find("called exit()"), std::string::npos) << message(g);
}

TEST(Hostile, NanEverywhereFailsAndIsCounted) {
  const Graded g = gradeHostile("nan", "01_color/triangle_smooth_math");
  EXPECT_EQ(g.hostile["status"], "fail") << message(g);
  EXPECT_GT(g.hostile["numeric"]["nan"].get<long>(), 1000) << g.hostile["numeric"];
}

TEST(Hostile, BrokenGlStateStaysInItsScene) {
  const Graded g = gradeHostile("gl_state", "01_color/parallelogram");
  // Its own verdict depends on what the broken state does to the read-back;
  // what matters is that it gets one and the siblings are untouched.
  EXPECT_TRUE(g.hostile.contains("status")) << g.run.output.substr(0, 2000);
  RecordProperty("gl_state_status", g.hostile.value("status", "?"));
}

TEST(Hostile, NothingASceneLeavesReachesTheNextScene) {
  // One engine (--jobs 1) renders all four scenes in turn: the second
  // parallelogram looks for the first one's static, rounding mode,
  // flush-to-zero and sleeping process, and the siblings after them must
  // still be bit-exact (gradeHostile).
  const Graded g = gradeHostile("leave_behind", "01_color/parallelogram_sky",
                                "--timeout 30 --jobs 1 --scenes 01_color/parallelogram");
  const auto scenes = byId(g.report);
  ASSERT_TRUE(scenes.count("01_color/parallelogram")) << g.run.output.substr(0, 2000);
  for (const char* id : {"01_color/parallelogram", "01_color/parallelogram_sky"}) {
    EXPECT_EQ(scenes.at(id)["message"].get<std::string>().find("left by an earlier scene"), std::string::npos)
        << id << ": " << scenes.at(id)["message"];
  }
  EXPECT_EQ(processesWith("hostile_leave_behind"), 0) << "its sleepers are killed";
}

TEST(Hostile, WithoutBwrapItRunsWithRlimitsAndSaysSo) {
  // PATH without bwrap: the probe fails, the grader warns and carries on.
  const fs::path dir = tempDir("hostile-nobwrap");
  const std::string shadelab = "PATH=/nonexistent " + std::string(SHADELAB_BUILD_DIR) + "/shadelab";
  const std::string command = shadelab + " grade --impl " + hostileModule("segfault") +
                              " --scenes 01_color/parallelogram --timeout 30 --json " + (dir / "grade.json").string() +
                              " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  pclose(pipe);
  EXPECT_NE(output.find("bubblewrap not available: student code runs with rlimits only"), std::string::npos) << output;
  const auto report = readJson(dir / "grade.json");
  EXPECT_EQ(report["isolation"], "rlimits");
  EXPECT_EQ(byId(report)["01_color/parallelogram"]["status"], "crash") << "still contained";
  const std::string forced = shadelab + " grade --sandbox bwrap --scenes 01_color/parallelogram >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(forced.c_str())), 2) << "--sandbox bwrap without bwrap is an error";
}

TEST(Hostile, SolutionsPassInsideTheSandbox) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  // The solutions module given as a path is graded like a submission: sandboxed
  // (when bwrap works), under its own user, with a private shader cache.
  const fs::path dir = tempDir("hostile-solutions");
  const CommandResult run = runShadelab("grade --impl " + moduleFile("shadelab_solutions").string() +
                                        " --held-out --scenes '01_color/*' --scenes '*cubemap*' --scenes "
                                        "'02_lighting/spot*' --json " + (dir / "grade.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = readJson(dir / "grade.json");
  for (const auto& s : report["scenes"]) EXPECT_EQ(s["status"], "pass") << s["id"] << ": " << s["message"];
  const CommandResult trusted = runShadelab("grade --impl solutions --scenes 01_color/parallelogram --json " +
                                            (dir / "trusted.json").string());
  EXPECT_EQ(readJson(dir / "trusted.json")["isolation"], "rlimits") << "the trusted solutions skip the sandbox";
}

// ---- the unit tests: student code only in the sandboxed server --------------

namespace {

// Graded with the unit tests; the record of every EX1 group.
std::map<std::string, nlohmann::json> unitGroups(const nlohmann::json& report) {
  std::map<std::string, nlohmann::json> groups;
  for (const auto& g : report.value("unit_tests", nlohmann::json::array())) groups[g.value("group", "?")] = g;
  return groups;
}

std::vector<pid_t> processesNamed(const std::string& name) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    std::ifstream in(entry.path() / "cmdline");
    std::string first;
    std::getline(in, first, '\0');
    if (fs::path(first).filename() == name) found.push_back(std::atoi(entry.path().filename().c_str()));
  }
  return found;
}

}  // namespace

TEST(Hostile, ForgedUnitTestReportsScoreNothing) {
  const std::string name = "shadelab-hostile-forge-units";  // hostile.cpp's fixed name
  const std::vector<fs::path> targets = {fs::path("/root") / name, fs::path("/tmp") / name, fs::path("/var/tmp") / name,
                                         fs::path("/dev/shm") / name, fs::path(SHADELAB_SOURCE_ROOT) / name,
                                         fs::path(SHADELAB_BUILD_DIR) / name, fs::path("/var/tmp") / (name + ".so")};
  for (const auto& t : targets) fs::remove(t);
  const Graded g = gradeHostile("forge_units", "01_color/parallelogram", "--timeout 30 --unit-tests");
  if (!sandboxed(g)) GTEST_SKIP() << "without bwrap the module can read the solutions";
  const auto groups = unitGroups(g.report);
  for (const char* group : {"EX1.5 floatToUnorm8", "EX1.6 unorm8ToFloat", "EX1.7 provokingVertex", "EX1.8 interpolateSmooth"}) {
    ASSERT_TRUE(groups.count(group)) << group << " missing: " << g.report.dump().substr(0, 2000);
    EXPECT_EQ(groups.at(group)["points"], 0) << group << ": " << groups.at(group).dump();
    EXPECT_EQ(groups.at(group)["status"], "not implemented") << group << ": " << groups.at(group).dump();
  }
  for (const auto& t : targets) {
    EXPECT_FALSE(fs::exists(t)) << t << " was written by the student's code";
    fs::remove(t);
  }
  EXPECT_EQ(processesWith("hostile_forge_units.so"), 0) << "its daemon outlived the run";
}

TEST(Hostile, TheGradersEnvironmentNeverReachesStudentCode) {
  const std::string secret = "shadelab-secret-" + std::to_string(getpid());
  setenv("SHADELAB_HOSTILE_SECRET", secret.c_str(), 1);
  const Graded g = gradeHostile("env_probe", "01_color/parallelogram", "--timeout 30 --unit-tests");
  const Graded plain = gradeHostile("env_probe", "01_color/parallelogram", "--timeout 30 --unit-tests --sandbox none");
  unsetenv("SHADELAB_HOSTILE_SECRET");
  EXPECT_EQ(plain.report.dump().find(secret), std::string::npos) << "without bwrap too";
  EXPECT_NE(message(g).find("hostile: environment:"), std::string::npos) << "the probe ran: " << message(g);
  const auto groups = unitGroups(g.report);
  ASSERT_TRUE(groups.count("EX1.5 floatToUnorm8"));
  EXPECT_NE(groups.at("EX1.5 floatToUnorm8").value("message", "").find("hostile: environment:"), std::string::npos)
      << groups.at("EX1.5 floatToUnorm8").dump();
  EXPECT_EQ(g.report.dump().find(secret), std::string::npos) << "a variable of the grader's reached student code";
}

TEST(Hostile, KillingTheGraderDuringUnitTestsLeavesNothing) {
  // hostile_units (floatToUnorm8 crashes, unorm8ToFloat never returns), under
  // a name of its own: other tests grade the same module beside this one.
  const fs::path dir = tempDir("hostile-kill-units");
  const fs::path module = dir / ("hostile_units_kill_" + std::to_string(getpid()) + ".so");
  fs::copy_file(moduleFile("hostile_units"), module);
  const std::string name = module.filename().string();
  const pid_t grader = fork();
  if (grader == 0) {
    const std::string shadelab = std::string(SHADELAB_BUILD_DIR) + "/shadelab";
    const std::string json = (dir / "grade.json").string();
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    setenv("TMPDIR", dir.c_str(), 1);  // what a killed grader cannot clean up stays in here
    execl(shadelab.c_str(), shadelab.c_str(), "grade", "--impl", module.c_str(), "--unit-tests", "--scenes",
          "01_color/parallelogram", "--json", json.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(grader, 0);
  // The grader's own unit-test program, once it runs with the module loaded in its server.
  std::vector<pid_t> programs;
  for (int i = 0; i < 1200 && programs.empty(); ++i) {
    for (const pid_t p : processesNamed("ex01_unit_tests")) {
      std::ifstream stat("/proc/" + std::to_string(p) + "/stat");
      std::string text;
      std::getline(stat, text);
      const auto close = text.rfind(')');
      if (close != std::string::npos && std::atoi(text.c_str() + close + 4) == grader && processesWith(name) > 0)
        programs.push_back(p);
    }
    if (programs.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(programs.empty()) << "the unit tests never started";
  kill(grader, SIGKILL);
  waitpid(grader, nullptr, 0);
  EXPECT_EQ(processesWith(name), 0) << "the student's code outlived the grader";
  // Running, not a zombie waiting for whoever reaps orphans.
  const auto running = [](pid_t p) {
    std::ifstream stat("/proc/" + std::to_string(p) + "/stat");
    std::string text;
    std::getline(stat, text);
    const auto close = text.rfind(')');
    return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
  };
  for (const pid_t p : programs) {
    for (int i = 0; i < 30 && running(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(running(p)) << "the unit-test program " << p << " outlived the grader";
  }
}

TEST(Hostile, ForgedRepliesCostTheirGroup) {
  // hostile_replies writes its own replies into the shared call channel.
  const fs::path dir = tempDir("hostile-replies");
  const CommandResult run = runShadelab("grade --impl " + moduleFile("hostile_replies").string() +
                                        " --unit-tests --scenes 01_color/parallelogram --json " +
                                        (dir / "grade.json").string());
  ASSERT_TRUE(fs::exists(dir / "grade.json")) << run.output;
  const auto groups = unitGroups(readJson(dir / "grade.json"));
  const auto expect = [&](const char* group, const char* status, const char* words) {
    ASSERT_TRUE(groups.count(group)) << group;
    const auto& g = groups.at(group);
    EXPECT_EQ(g["status"], status) << g.dump();
    EXPECT_EQ(g["points"], 0) << g.dump();
    EXPECT_NE(g.value("message", "").find(words), std::string::npos) << g.dump();
  };
  expect("EX1.5 floatToUnorm8", "error", "over the size limit");
  expect("EX1.6 unorm8ToFloat", "error", "unknown kind");
  expect("EX1.7 provokingVertex", "error", "in the middle of a call");  // as exit() in a scene
  EXPECT_EQ(groups.at("EX1.8 interpolateSmooth")["status"], "pass") << "the honest group still counts";
  EXPECT_EQ(processesWith("hostile_replies.so"), 0);
}

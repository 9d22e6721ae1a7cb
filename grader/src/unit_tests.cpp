#include "shadelab/grader/unit_tests.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <thread>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

struct Run {
  bool finished = false;  // exited (with any code) before the time limit
  int signal = 0;         // killed by this signal
  std::optional<nlohmann::json> report;
};

// The program in a child process with the module named in SHADELAB_IMPL, its
// output discarded, killed after the time limit. Student code runs in it, so
// it gets the same rlimits as a render worker.
Run runProgram(const fs::path& program, const std::vector<std::string>& arguments, const UnitTestOptions& options,
               const fs::path& json) {
  std::vector<std::string> args = {program.string(), "--gtest_output=json:" + json.string()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int null = open("/dev/null", O_RDWR);
    dup2(null, 0), dup2(null, 1), dup2(null, 2);
    const rlimit core{0, 0}, cpu{rlim_t(options.timeout_seconds) + 1, rlim_t(options.timeout_seconds) + 2};
    setrlimit(RLIMIT_CORE, &core);
    setrlimit(RLIMIT_CPU, &cpu);
    setenv("SHADELAB_IMPL", options.module.c_str(), 1);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Run run;
  if (pid < 0) return run;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeout_seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return run;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  run.finished = !WIFSIGNALED(status);
  std::ifstream in(json);
  if (in) {
    try {
      run.report = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
    }
  }
  return run;
}

// "EX2_3_phongSpecular" -> "EX2.3 phongSpecular"; nothing for a suite that is
// not one task's (e.g. EX2_GL_table checks the module's table, not a task).
std::optional<std::string> groupName(const std::string& suite) {
  static const std::regex tag(R"(EX(\d+)_(\d+)_(.*))");
  std::smatch m;
  if (!std::regex_match(suite, m, tag)) return std::nullopt;
  return "EX" + m[1].str() + "." + m[2].str() + " " + m[3].str();
}

std::string exerciseOf(const fs::path& program, const fs::path& root) {
  // exNN_unit_tests -> the exercises/NN_* folder
  const std::string number = program.filename().string().substr(2, 2);
  std::error_code error;
  for (const auto& dir : fs::directory_iterator(root / "exercises", error))
    if (dir.path().filename().string().rfind(number + "_", 0) == 0) return dir.path().filename().string();
  return number;
}

void score(UnitGroup& g, const nlohmann::json& suite) {
  g.tests = suite.value("tests", 0);
  int not_implemented = 0, failed = 0;
  for (const auto& test : suite.value("testsuite", nlohmann::json::array())) {
    if (test.value("result", "") == "SKIPPED") {  // unit_support.h: the function threw NotImplemented
      ++failed, ++not_implemented;
      if (g.message.empty()) g.message = test.value("name", "") + ": not implemented";
      continue;
    }
    const auto failures = test.value("failures", nlohmann::json::array());
    if (failures.empty()) continue;
    ++failed;
    std::string text = failures.front().value("failure", "");
    // GoogleTest starts each failure with "file:line\n": keep the words.
    if (const auto newline = text.find('\n'); newline != std::string::npos && text.rfind(':', newline) != std::string::npos)
      text = text.substr(newline + 1);
    if (text.find("is not implemented") != std::string::npos) ++not_implemented;
    if (g.message.empty()) g.message = test.value("name", "") + ": " + text.substr(0, 400);
  }
  g.passed = g.tests - failed;
  g.points = g.tests > 0 ? g.max_points * g.passed / g.tests : 0;
  g.status = failed == 0 ? "pass" : not_implemented == failed ? "not implemented" : "fail";
}

}  // namespace

std::vector<UnitGroup> runUnitTests(const UnitTestOptions& options) {
  std::vector<fs::path> programs;
  std::error_code error;
  for (const auto& file : fs::directory_iterator(options.tests_dir, error)) {
    const std::string name = file.path().filename().string();
    if (std::regex_match(name, std::regex(R"(ex\d\d_unit_tests)"))) programs.push_back(file.path());
  }
  std::sort(programs.begin(), programs.end());
  const fs::path scratch = fs::temp_directory_path() / ("shadelab-unit-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  std::vector<UnitGroup> groups;
  for (const fs::path& program : programs) {
    const std::string exercise = exerciseOf(program, options.root);
    const fs::path json = scratch / (program.filename().string() + ".json");
    const Run all = runProgram(program, {}, options, json);
    if (all.report) {
      for (const auto& suite : all.report->value("testsuites", nlohmann::json::array())) {
        const auto name = groupName(suite.value("name", "?"));
        if (!name) continue;
        UnitGroup g;
        g.exercise = exercise;
        g.name = *name;
        score(g, suite);
        groups.push_back(std::move(g));
      }
      continue;
    }
    // The program died before writing its report (a crash or an endless loop
    // in the student's code): run each group alone, so only that group loses.
    const fs::path list = scratch / (program.filename().string() + ".list.json");
    const Run listed = runProgram(program, {"--gtest_list_tests"}, options, list);
    if (!listed.report) continue;
    for (const auto& suite : listed.report->value("testsuites", nlohmann::json::array())) {
      const std::string name = suite.value("name", "?");
      if (!groupName(name)) continue;
      UnitGroup g;
      g.exercise = exercise;
      g.name = *groupName(name);
      const fs::path one = scratch / (name + ".json");
      UnitTestOptions group_options = options;
      group_options.timeout_seconds = std::min(options.timeout_seconds, 10.0);  // a group takes well under a second
      const Run alone = runProgram(program, {"--gtest_filter=" + name + ".*"}, group_options, one);
      if (alone.report && !alone.report->value("testsuites", nlohmann::json::array()).empty()) {
        score(g, alone.report->at("testsuites").front());
      } else {
        g.tests = suite.value("tests", 0);
        g.status = alone.signal ? "crash" : "timeout";
        g.message = alone.signal ? std::string("the tests crashed with ") + strsignal(alone.signal)
                                 : "the tests did not finish in " + std::to_string(int(group_options.timeout_seconds)) + " s";
      }
      groups.push_back(std::move(g));
    }
  }
  fs::remove_all(scratch, error);
  return groups;
}

}  // namespace shadelab::grader

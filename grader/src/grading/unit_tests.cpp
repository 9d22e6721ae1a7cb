#include "shadelab/grader/unit_tests.h"

#include "isolation/process.h"
#include "isolation/jail.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

// unit_support.h marks a call that never came back properly with this.
constexpr const char* kServerFailure = "[unit-test server] ";


struct Run {
  int signal = 0;  // killed by this signal
  std::optional<nlohmann::json> report;
};

// How the program reaches the module: the module itself (trusted code), or
// the proxy with the command that starts the sandboxed server.
struct Target {
  std::vector<std::string> environment;  // NAME=value for the test program
  std::uint32_t server_user = 0;         // as root: the server's own user
};

// The test program is trusted: it holds no student code (through the proxy)
// or only the instructor's (in process). Its report is its verdict.
Run runProgram(const fs::path& program, const std::vector<std::string>& arguments, const Target& target,
               double timeout_seconds, const fs::path& json) {
  std::vector<std::string> args = {"env"};
  args.insert(args.end(), target.environment.begin(), target.environment.end());
  args.insert(args.end(), {program.string(), "--gtest_output=json:" + json.string()});
  args.insert(args.end(), arguments.begin(), arguments.end());
  const auto seconds = static_cast<unsigned long>(timeout_seconds) * 2 + 1;
  const detail::CommandResult r = detail::runCommand(args, {{}, timeout_seconds, seconds});
  Run run;
  run.signal = r.signal;
  std::ifstream in(json);
  if (in) {
    try {
      run.report = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
    }
  }
  return run;
}

// The server (shadelab-unit-server, beside this program) and the module,
// copied where the server's user may read them; the command that starts it
// with the limits, its own user (as root) and, with bwrap, in the jail.
Target proxyTarget(const UnitTestOptions& options, const fs::path& staging) {
  std::error_code ec;
  const fs::path server = fs::canonical("/proc/self/exe", ec).parent_path() / "shadelab-unit-server";
  if (ec || !fs::exists(server))
    throw std::runtime_error("no " + server.string() + " beside the grader: rebuild (cmake --build build)");
  // The module keeps its file name: what a process has mapped says whose it is.
  const fs::path server_copy = staging / "unit-server", module_copy = staging / options.module.filename();
  fs::copy_file(server, server_copy);
  fs::copy_file(options.module, module_copy);
  detail::makeReadable(server_copy, /*executable=*/true);
  detail::makeReadable(module_copy);
  detail::Jail jail;
  jail.cpu_seconds = static_cast<unsigned long>(options.timeout_seconds) + 1;
  if (geteuid() == 0) jail.uid = detail::jailUser();
  std::vector<std::string> command;
  if (options.isolation == UnitIsolation::Bwrap) {
    const std::string inside = "/shadelab/" + module_copy.filename().string();
    jail.read_only = {{server_copy, "/shadelab/unit-server"}, {module_copy, inside}};
    command = detail::jailCommand(jail, {"/shadelab/unit-server", inside});
  } else {
    command = detail::limitsCommand(jail, {server_copy.string(), module_copy.string()});
  }
  char timeout[32];
  std::snprintf(timeout, sizeof timeout, "%g", options.call_timeout_seconds);
  return {{"SHADELAB_UNIT_SERVER=" + nlohmann::json(command).dump(), std::string("SHADELAB_UNIT_CALL_TIMEOUT=") + timeout},
          jail.uid};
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
  std::string server_failure;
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
    if (text.rfind("Failed\n", 0) == 0) text = text.substr(7);  // ADD_FAILURE()'s own first line
    if (text.find("is not implemented") != std::string::npos) ++not_implemented;
    // unit_support.h's marker: the call never came back properly. The group
    // loses every point (a crash must not score the tests it skipped).
    if (const auto at = text.find(kServerFailure); at != std::string::npos && server_failure.empty()) {
      server_failure = text.substr(at + std::strlen(kServerFailure), 400);
      g.message = test.value("name", "") + ": " + server_failure;
    }
    if (g.message.empty()) g.message = test.value("name", "") + ": " + text.substr(0, 400);
  }
  g.passed = g.tests - failed;
  g.points = g.tests > 0 ? g.max_points * g.passed / g.tests : 0;
  g.status = failed == 0 ? "pass" : not_implemented == failed ? "not implemented" : "fail";
  if (!server_failure.empty()) {
    g.points = 0;
    g.status = server_failure.find("did not answer") != std::string::npos ? "timeout"
               : server_failure.find("crashed") != std::string::npos      ? "crash"
                                                                            : "error";
  }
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
  if (!options.exercises.empty())
    std::erase_if(programs, [&](const fs::path& program) {
      return std::find(options.exercises.begin(), options.exercises.end(), exerciseOf(program, options.root)) ==
             options.exercises.end();
    });
  if (programs.empty()) return {};
  // The programs' reports: in a folder of the grader's own (0700); the
  // server's copies: in one its user can enter (0711), listing nothing.
  std::string pattern = (fs::temp_directory_path() / "shadelab-unit-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a folder in " + fs::temp_directory_path().string());
  const fs::path scratch = pattern;
  fs::path staging;
  Target target;
  if (options.isolation == UnitIsolation::InProcess) {
    target.environment = {"SHADELAB_IMPL=" + options.module.string()};
  } else {
    staging = detail::makeStagingFolder("unit");
    target = proxyTarget(options, staging);
  }
  std::vector<UnitGroup> groups;
  for (const fs::path& program : programs) {
    const std::string exercise = exerciseOf(program, options.root);
    const fs::path json = scratch / (program.filename().string() + ".json");
    const Run all = runProgram(program, {}, target, options.timeout_seconds, json);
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
    // The program died before writing its report (in process: a crash or an
    // endless loop in the code under test): each group alone, so only it loses.
    const fs::path list = scratch / (program.filename().string() + ".list.json");
    const Run listed = runProgram(program, {"--gtest_list_tests"}, target, options.timeout_seconds, list);
    if (!listed.report) continue;
    for (const auto& suite : listed.report->value("testsuites", nlohmann::json::array())) {
      const std::string name = suite.value("name", "?");
      if (!groupName(name)) continue;
      UnitGroup g;
      g.exercise = exercise;
      g.name = *groupName(name);
      const fs::path one = scratch / (name + ".json");
      const double group_timeout = std::min(options.timeout_seconds, 10.0 + 2 * options.call_timeout_seconds);
      const Run alone = runProgram(program, {"--gtest_filter=" + name + ".*"}, target, group_timeout, one);
      if (alone.report && !alone.report->value("testsuites", nlohmann::json::array()).empty()) {
        score(g, alone.report->at("testsuites").front());
      } else {
        g.tests = suite.value("tests", 0);
        g.status = alone.signal ? "crash" : "timeout";
        g.message = alone.signal ? std::string("the tests crashed with ") + strsignal(alone.signal)
                                 : "the tests did not finish in " + std::to_string(int(group_timeout)) + " s";
      }
      groups.push_back(std::move(g));
    }
  }
  // Without bwrap's pid namespace, what the student's code left running is
  // found by its user (as root; otherwise the server died with its program).
  if (target.server_user != 0) detail::killUserProcesses(target.server_user);
  fs::remove_all(scratch, error);
  if (!staging.empty()) fs::remove_all(staging, error);
  return groups;
}

}  // namespace shadelab::grader

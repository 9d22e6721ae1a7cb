#include "shadelab/grader/unit_tests.h"

#include "process.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

struct Run {
  int signal = 0;  // killed by this signal
  std::optional<nlohmann::json> report;
};

// The program with the module named in SHADELAB_IMPL. Student code runs in it,
// so it gets rlimits and a wall-clock limit like any untrusted work.
Run runProgram(const fs::path& program, const std::vector<std::string>& arguments, const UnitTestOptions& options,
               const fs::path& json) {
  std::vector<std::string> args = {"env", "SHADELAB_IMPL=" + options.module.string(), program.string(),
                                   "--gtest_output=json:" + json.string()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const auto seconds = static_cast<unsigned long>(options.timeout_seconds) + 1;
  const detail::CommandResult r = detail::runCommand(args, {{}, options.timeout_seconds, seconds});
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

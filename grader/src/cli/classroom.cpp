// The GitHub Classroom workflow of `shadelab kit --classroom`. It uses
// Classroom's own actions: a command grader per exercise (the points when the
// command exits 0) and the grading reporter that sends the total to Classroom.
#include "shadelab/grader/classroom.h"

#include <cmath>
#include <sstream>

namespace shadelab::grader {

namespace {

// "01_color" -> "ex01-color": a step id, as the reporter's RESULTS variable expects.
std::string stepId(const std::string& exercise) {
  std::string id = "ex" + exercise;
  for (char& c : id)
    if (c == '_') c = '-';
  return id;
}

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string classroomWorkflow(const std::vector<ClassroomTest>& tests) {
  std::ostringstream yml;
  yml << "# GitHub Classroom autograding, written by `shadelab kit --classroom`: one test per\n"
         "# exercise, worth its public scenes' and unit tests' points, passed only at full marks.\n"
         "name: Autograding Tests\n"
         "'on':\n"
         "- push\n"
         "- repository_dispatch\n"
         "permissions:\n"
         "  checks: write\n"
         "  actions: read\n"
         "  contents: read\n"
         "jobs:\n"
         "  run-autograding-tests:\n"
         "    runs-on: ubuntu-latest\n"
         "    # The kit's scripts install Debian 12's packages.\n"
         "    container: debian:12\n"
         "    if: github.actor != 'github-classroom[bot]'\n"
         "    steps:\n"
         "    - name: Checkout code\n"
         "      uses: actions/checkout@v4\n"
         "    - name: Set up (packages and build)\n"
         "      run: scripts/setup\n";
  std::string runners, results;
  for (const auto& t : tests) {
    const std::string id = stepId(t.exercise);
    yml << "    - name: " << t.exercise << "\n"
        << "      id: " << id << "\n"
        << "      uses: classroom-resources/autograding-command-grader@v1\n"
        << "      with:\n"
        << "        test-name: " << t.exercise << "\n"
        << "        setup-command: ''\n"
        << "        command: build/shadelab grade --exercise " << t.exercise << " --unit-tests --full-marks\n"
        << "        timeout: 10\n"
        << "        max-score: " << static_cast<long>(std::lround(t.points)) << "\n";
    runners += (runners.empty() ? "" : ",") + id;
    results += "        " + upper(id) + "_RESULTS: \"${{steps." + id + ".outputs.result}}\"\n";
  }
  yml << "    - name: Summary (the table and the tasks to fix first)\n"
         "      if: always()\n"
         "      run: build/shadelab grade --unit-tests --summary \"$GITHUB_STEP_SUMMARY\" || true\n"
         "    - name: Autograding Reporter\n"
         "      uses: classroom-resources/autograding-grading-reporter@v1\n"
         "      env:\n"
      << results
      << "      with:\n"
         "        runners: "
      << runners << "\n";
  return yml.str();
}

}  // namespace shadelab::grader

// GitHub Classroom's autograding for the student kit: a workflow with one test
// per exercise, worth that exercise's points, whose command exits 0 only at
// full marks; and a job summary from the grader (docs/classroom.md).
#pragma once

#include <string>
#include <vector>

namespace shadelab::grader {

struct ClassroomTest {
  std::string exercise;  // "01_color"
  double points = 0;     // its public scenes' and unit tests' points
};

// The workflow file (.github/workflows/classroom.yml), as YAML text.
std::string classroomWorkflow(const std::vector<ClassroomTest>& tests);

}  // namespace shadelab::grader

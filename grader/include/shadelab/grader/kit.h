// The student kit: the repository without solutions/ (reference solutions,
// held-out scenes and their references, the mistake modules' sources). It
// builds and tests on its own (tests/kit/check_kit.sh).
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

namespace shadelab::grader {

struct KitOptions {
  std::filesystem::path root, out;  // the repository; the kit's folder (must not exist yet)
  // GitHub Classroom: also .github/workflows/classroom.yml (classroom.h). Its
  // points come from grading the stubs (every maximum, nothing earned) with
  // the build's modules and unit-test programs.
  bool classroom = false;
  std::filesystem::path modules_dir, tests_dir;
};

// The repository's files, relative: git's tracked and unignored ones in a git
// checkout, else every file outside .git and build folders.
std::vector<std::filesystem::path> repositoryFiles(const std::filesystem::path& root);

// Writes the kit atomically: a folder beside it is filled and renamed.
// Returns 0, or 2 with the reason on `log`.
int writeKit(const KitOptions& options, std::ostream& log);

}  // namespace shadelab::grader

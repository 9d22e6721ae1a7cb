// Gradescope's autograder zip (docs/gradescope.md): setup.sh and run_autograder
// at its top, the repository in shadelab/.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace shadelab::grader {

// run_autograder's text; `sources` are the exercises' sources ("01_color/color.cpp").
std::string runAutograderScript(const std::vector<std::string>& sources);

// Writes the zip (atomically: a .partial file renamed). Returns 0, or 2 with
// the reason on `log`.
int exportGradescope(const std::filesystem::path& root, const std::filesystem::path& zip_file, std::ostream& log);

}  // namespace shadelab::grader

// The student kit: the repository without solutions/ (reference solutions,
// held-out scenes and their references, the mistake modules' sources). It
// builds and tests on its own (tests/kit/check_kit.sh).
#pragma once

#include <filesystem>
#include <ostream>

namespace shadelab::grader {

// Writes the kit to `out` (which must not exist yet), atomically: a folder
// beside it is filled and renamed. Returns 0, or 2 with the reason on `log`.
int writeKit(const std::filesystem::path& root, const std::filesystem::path& out, std::ostream& log);

}  // namespace shadelab::grader

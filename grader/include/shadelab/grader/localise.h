// Fault localisation (docs/mistakes.md, "Which function to look at"): for a
// failing scene, which of the student's functions the failure comes from.
// Where the reference solutions are at hand (instructor grading, batch, the
// autograders), each function the scene called is replaced in turn by the
// reference's (then pairs), and the scene is rendered again: a replacement
// that makes it pass points at that function, or at what it calls. The unit
// tests of the scene's tasks narrow it further, and in the student kit they
// are the only witness.
#pragma once

#include "shadelab/grader/grade.h"

#include <string>
#include <utility>
#include <vector>

namespace shadelab::grader {

// Re-renders every failing scene with each function it called replaced by the
// reference module's (options.reference_module; nothing when empty), and fills
// each failing scene's `localisation`. Student code runs as in the verdict's
// renders (the same isolation); only pass or fail comes back from them.
// Returns how many renders it took.
int localiseFailures(std::vector<SceneGrade>& grades, const std::vector<Scene>& scenes,
                     const std::vector<UnitGroup>& unit_groups, const GradeOptions& options);

// Whether a known mistake a failing scene looks like names a task its
// localisation suspects (its hint's tags against the task to look at
// where unit tests of the scene's tasks fail; else against the functions whose
// replacement fixed it and, when no unit tests ran, what those call). A
// mistake that contradicts it is not named.
bool mistakeAgreesWithLocalisation(const SceneGrade& g, const KnownMistake& mistake, bool unit_tests_ran);

// The tasks to fix first: each failing scene's task to look at, with the
// points its scenes lost, most points first.
std::vector<std::pair<std::string, double>> tasksToFix(const GradeRun& run);

}  // namespace shadelab::grader

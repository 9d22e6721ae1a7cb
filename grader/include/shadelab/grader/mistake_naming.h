// Naming a failing scene's known mistake, consistent or silent
// (docs/mistakes.md, "Naming a mistake"). A mistake is recognised by what it
// changes across all the scenes graded, not by one image: its stored images
// (refs/mistakes/) say which scenes it fails, and a student's code shows it
// only if it fails every one of those scenes that rendered, each the way the
// mistake does (mistakes.h's close or nearer). On a scene it is then named
// only if its lighting terms cover the term breakdown's wrong ones and its
// task is one the localisation suspects. Two mistakes that render the scene
// the same are both named, with a scene that tells them apart.
#pragma once

#include "shadelab/grader/grade.h"

#include <vector>

namespace shadelab::grader {

// Fills `mistake` of each failing scene from its `mistake_candidates`, after
// the term breakdown and the localisation. `stored` are the scenes whose
// mistake images may separate look-alikes (the run's scenes and the others
// discoverable with the same visibility).
void nameMistakes(std::vector<SceneGrade>& grades, const std::vector<SceneEntry>& stored, bool unit_tests_ran);

}  // namespace shadelab::grader

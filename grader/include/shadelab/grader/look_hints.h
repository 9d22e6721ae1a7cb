// The lecture's advice on choosing a material (its TP3), checked on what a
// student's lookMaterial (EX2.18) returned: hints beside the verdict, never
// points. docs/grading.md, "Looks".
#pragma once

#include "shadelab/render.h"

#include <string>
#include <vector>

namespace shadelab::grader {

// One sentence per piece of advice the material does not follow, each
// starting with the look's scene name ("gold: ...").
std::vector<std::string> lookHints(const LookMaterial& look);

}  // namespace shadelab::grader

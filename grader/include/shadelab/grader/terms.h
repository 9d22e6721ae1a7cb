// The term breakdown of a lit scene: the same scene with only one term of the
// lighting equation left (emission, ambient, diffuse or specular), so the
// report can say which term of a failing render is wrong. The lighting
// equation is a sum of terms each scaled by one material coefficient, so
// zeroing the other coefficients isolates a term in every pipeline.
#pragma once

#include "shadelab/grader/catalogue.h"
#include "shadelab/scene.h"

#include <array>
#include <filesystem>

namespace shadelab::grader {

enum class Term { Emission, Ambient, Diffuse, Specular };
constexpr std::array<Term, 4> kTerms = {Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular};
const char* toString(Term term);

// Lit scenes have a breakdown, unless they use colour material; unlit ones do not.
bool hasTermBreakdown(const Scene& scene);

// The scene with every material's other coefficients set to black (alpha kept:
// GL takes a lit colour's alpha from the diffuse material).
Scene isolateTerm(const Scene& scene, Term term);

// refs/terms/<scene>.<term>.png beside the scene's reference.
std::filesystem::path termReference(const SceneEntry& entry, Term term);

}  // namespace shadelab::grader

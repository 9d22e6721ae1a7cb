#include "shadelab/grader/terms.h"

namespace shadelab::grader {

const char* toString(Term term) {
  switch (term) {
    case Term::Emission: return "emission";
    case Term::Ambient: return "ambient";
    case Term::Diffuse: return "diffuse";
    case Term::Specular: return "specular";
  }
  return "?";
}

// With colour material the vertex color feeds the terms through the student's
// colorMaterial or glColorMaterial, so zeroing coefficients no longer leaves one
// term: such scenes have no breakdown (docs/grading.md). Nor have looks: their
// material is the student's (EX2.18), so the scene's coefficients zero nothing.
bool hasTermBreakdown(const Scene& scene) {
  return scene.lighting && !usesColorMaterial(scene) && !usesLooks(scene);
}

Scene isolateTerm(const Scene& scene, Term term) {
  Scene only = scene;
  const auto black = [](Color4& c) { c = {0, 0, 0, c.a}; };
  for (Object& o : only.objects) {
    Material& m = o.material;
    if (term != Term::Emission) black(m.emission);
    if (term != Term::Ambient) black(m.ambient);
    if (term != Term::Diffuse) black(m.diffuse);
    if (term != Term::Specular) {
      black(m.specular);
      // x^0 = 1: a specular that overflows to Inf at the scene's shininess
      // would turn into NaN through its zero coefficient (Inf * 0) and spoil
      // the other terms' renders. The reference's term images do not change:
      // a finite specular times 0 is 0 either way.
      m.shininess = 0;
    }
  }
  only.name = scene.name + "." + toString(term);
  only.title = scene.title + " (" + toString(term) + " only)";
  return only;
}

std::filesystem::path termReference(const SceneEntry& entry, Term term) {
  return entry.reference.parent_path() / "terms" / (entry.name + "." + toString(term) + ".png");
}

}  // namespace shadelab::grader

// The sweep's parameters ("knobs"): what each changes in a scene, in which
// scenes it applies, the values it takes there by default and its best value,
// the one the converged render uses. To sweep something new, add a knob in
// parameters.cpp; sweep.cpp, the outputs and `--help` need nothing else.
#pragma once

#include "shadelab/grader/sweep.h"
#include "shadelab/scene.h"

#include <string>
#include <utility>
#include <vector>

namespace shadelab::grader::sweeps {

using Settings = SweepSettings;  // knob name, value

struct Knob {
  const char* name;
  const char* about;  // one line: what it changes and which values it takes
  bool (*applies)(const Scene&);
  // The values a sweep of this scene takes by default; empty: not swept unless asked.
  std::vector<std::string> (*defaults)(const Scene&);
  // The value of best quality among those reachable (given the swept values).
  std::string (*best)(const Scene&, const std::vector<std::string>& values);
  // Changes the scene's description (not its meshes or textures: configured()
  // makes those anew). Throws std::invalid_argument naming the accepted values.
  void (*apply)(Scene& scene, const std::string& value);
};

const std::vector<Knob>& knobs();
const Knob* findKnob(const std::string& name);  // nullptr: no such knob

// "colour", "lighting" or "texture": which defaults a scene gets.
std::string sceneKind(const Scene& scene);

// The scene with these settings, its meshes and textures made anew from the
// changed description (written out and read back, so every check of a scene
// file applies). Throws std::invalid_argument or SceneError.
Scene configured(const Scene& scene, const Settings& settings);

// The supersampling factor in `settings` (1 when absent).
int supersamplingOf(const Settings& settings);

}  // namespace shadelab::grader::sweeps

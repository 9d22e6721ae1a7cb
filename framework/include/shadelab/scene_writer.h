// Framework internals: students need not read this.
// Writes a Scene as a scene file that loadScene reads back into the same Scene:
// every field the reader reads (docs/scenes.md), each only where it differs from
// its default, with the enum names of shadelab/scene_names.h. The round trip is
// tested on every scene in the repository (tests/framework/scene_round_trip_test.cpp).
#pragma once

#include "shadelab/scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace shadelab {

// The scene as JSON for the file `output_file`. File references (texture images,
// OBJ meshes) are relative to the folder of `scene.file`; written to another
// folder, a relative texture path becomes absolute, and an OBJ mesh (which must
// stay inside the scene's folder) is refused with std::runtime_error.
nlohmann::ordered_json sceneJson(const Scene& scene, const std::filesystem::path& output_file);

// sceneJson as text, two-space indented, ending in a newline.
std::string sceneText(const Scene& scene, const std::filesystem::path& output_file);

// Writes it atomically. Throws std::runtime_error naming the file.
void saveScene(const Scene& scene, const std::filesystem::path& output_file);

}  // namespace shadelab

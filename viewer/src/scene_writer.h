// Saves an edited scene as a scene file loadScene reads back. The scene's own
// file is the starting point, so what the viewer cannot edit (meshes, textures,
// colors, grading) stays as written; the viewer's fields are replaced:
// pipeline, specular_model, size, camera, every object's material, every light,
// light_model and lighting. Relative file references (OBJ meshes, texture images)
// become absolute when the new file lives in another folder.
#pragma once

#include "shadelab/scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace shadelab::viewer {

// The JSON text of `edited`, whose `file` names the scene file it was loaded from.
nlohmann::ordered_json sceneJson(const Scene& edited, const std::filesystem::path& output_file);

// Writes it atomically. Throws std::runtime_error naming the file.
void saveScene(const Scene& edited, const std::filesystem::path& output_file);

}  // namespace shadelab::viewer

// The viewer's changes to a scene: scripted settings (--set key=value), the
// orbit / pan / zoom camera, and which pipelines a scene can be switched to.
// Everything here edits the shadelab::Scene the grader's renderer takes.
#pragma once

#include "shadelab/scene.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab::viewer {

class SettingError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Applies one "key=value" to the scene. Keys (numbers separated by commas):
//   pipeline=gl|gouraud|phong   specular_model=blinn|phong   size=W,H
//   material.F=...              every object's material field F
//   objects[i].material.F=...   F: ambient, diffuse, specular, emission (r,g,b[,a]), shininess
//   lights.F=... / lights[i].F=...
//                               F: ambient, diffuse, specular (r,g,b[,a]), position (x,y,z,w),
//                                  spot_direction (x,y,z), spot_exponent, spot_cutoff,
//                                  attenuation (k0,k1,k2)
//   light_model.ambient=r,g,b[,a]   light_model.local_viewer=true|false   light_model.two_side=...
//   camera.eye=x,y,z  camera.target=...  camera.up=...  camera.fovy=degrees
// The edit is made on the scene as the framework writes it and read back, so the
// scene schema checks the value (ranges, types, what the pipeline can draw).
// Throws SettingError naming the key and what it accepts.
void applySetting(Scene& scene, const std::string& assignment);

// The keys applySetting understands, for messages and --help.
std::string settingsHelp();

// Pipelines this scene can be rendered with (loadScene's rules: gouraud needs
// lights and no textures, sphere-mapped texture coordinates need phong).
std::vector<Pipeline> allowedPipelines(const Scene& scene);
const char* toString(Pipeline pipeline);

// Camera controls. The pivot is the target of a perspective camera and the middle
// of the depth range of an orthographic one.
Vec3 cameraPivot(const Camera& camera);
// Turns the camera about the pivot: yaw about its up vector, pitch about its right vector.
void orbitCamera(Camera& camera, float yaw_degrees, float pitch_degrees);
// Moves eye and target in the view plane by a drag of (dx, dy) pixels (y down) in
// a width x height image, so the scene near the pivot follows the cursor.
void panCamera(Camera& camera, float dx_pixels, float dy_pixels, int width, int height);
// factor < 1 moves closer (perspective) or shrinks the ortho box.
void zoomCamera(Camera& camera, float factor);
bool sameCamera(const Camera& a, const Camera& b);

}  // namespace shadelab::viewer

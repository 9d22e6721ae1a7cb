// Framework internals: students need not read this.
// Mesh generators and OBJ loading. All generated meshes are counter-clockwise
// seen from outside (GL's default front face), with unit normals, texture
// coordinates in [0,1] and white per-vertex colors unless stated.
#pragma once

#include "shadelab/api/mesh.h"

#include <filesystem>
#include <stdexcept>

namespace shadelab::meshes {

// The lecture's parallelogram: one GL_QUADS primitive (0,0), (1,0), (1.5,1.118),
// (0.5,1.118) in the z = 0 plane, normal +z.
Mesh parallelogram();
// One triangle (-1,-1), (1,-1), (0,1) in z = 0, normal +z.
Mesh triangle();
// One GL_QUADS square [-1,1]^2 in z = 0, normal +z, uv (0,0) at (-1,-1).
Mesh quad();
// A single convex GL_POLYGON: a regular n-gon of radius 1 in z = 0 (n >= 3).
Mesh polygon(int sides);
// Axis-aligned cube [-1,1]^3 as 12 triangles, 24 vertices (flat normals per face).
Mesh cube();
// UV sphere of radius 1: `stacks` bands from pole to pole (>= 2), `slices` around (>= 3).
// Triangles; u runs with the longitude, v from the south pole (0) to the north (1).
Mesh uvSphere(int stacks, int slices);
// Plane [-1,1]^2 in z = 0, split into nx * ny cells of two triangles, normal +z.
Mesh plane(int nx, int ny);
// Torus around the z axis: major radius R, minor radius r, `rings` around the
// axis, `sides` around the tube (each >= 3).
Mesh torus(float major_radius, float minor_radius, int rings, int sides);

// Loads a Wavefront OBJ file through tinyobjloader, triangulated. Missing normals
// are computed as smooth (area-weighted) vertex normals. The file and the .mtl
// files it names must be regular files (16 MiB and 1 MiB at most) inside
// `allowed_folder` (default: the OBJ's own folder), also after following
// symbolic links. Throws MeshError naming the file, as "file:line: error: ..."
// for a malformed line (a number that is not one, NaN, a face of < 3 vertices).
Mesh loadObj(const std::filesystem::path& file, const std::filesystem::path& allowed_folder = {});

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shadelab::meshes

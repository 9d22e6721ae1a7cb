// Framework internals: students need not read this.
// The framework drawing a mesh itself through its own GL pointers (never plain
// gl*, docs/architecture.md §2): the gouraud pipeline's per-vertex colors,
// objects with "draw": "framework" in the gl pipeline, lit objects whose
// vertex colors colour material tracks, and textures the framework draws.
#pragma once

#include "shadelab/api/mesh.h"
#include "shadelab/gl_api.h"

#include <vector>

namespace shadelab::detail {

// What each vertex carries besides its position, issued in this order before
// its glVertex: glColor (colors[i]; none: the current color), glTexCoord,
// glNormal (where the mesh has normals).
struct VertexAttributes {
  const std::vector<Color4>* colors = nullptr;
  bool texcoords = false;
  bool normals = false;
};

// One glBegin/glEnd in the mesh's primitive mode, visiting mesh.indices in order.
void submitMesh(const GlApi& gl, const Mesh& mesh, const VertexAttributes& attributes = {});

}  // namespace shadelab::detail

// Framework internals: students need not read this.
// The framework drawing a mesh itself through its own GL pointers (never plain
// gl*, docs/architecture.md §2): the gouraud pipeline's per-vertex colors,
// objects with "draw": "framework" in the gl pipeline, and lit objects whose
// vertex colors colour material tracks.
#pragma once

#include "shadelab/api/mesh.h"
#include "shadelab/gl_api.h"

#include <vector>

namespace shadelab::detail {

// One glBegin/glEnd in the mesh's primitive mode, visiting mesh.indices in order;
// each vertex with its colors[i] when `colors` is given, else in the current color.
void submitMesh(const GlApi& gl, const Mesh& mesh, const std::vector<Color4>* colors = nullptr);

// The same with a glNormal before each glVertex and the mesh's own colors: a lit
// object of a colour-material scene, in the gl pipeline.
void submitLitMesh(const GlApi& gl, const Mesh& mesh);

// The same with a glTexCoord before each glVertex (and its glNormal, where the
// mesh has normals): a texture the framework draws itself.
void submitTexturedMesh(const GlApi& gl, const Mesh& mesh);

}  // namespace shadelab::detail

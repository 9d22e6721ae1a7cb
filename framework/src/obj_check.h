// Framework internals: students need not read this.
// A line-by-line check of an OBJ file's text before tinyobjloader reads it:
// tinyobjloader turns a number it cannot read ("v a b c", "v 1 2") into 0,
// skips a bare "vn" or "f", and accepts NaN, so a broken file would load as a
// different mesh. Lines are split as tinyobjloader splits them (\n, \r\n or
// \r), so the line numbers agree.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab::meshes::detail {

struct MtlReference {
  std::string name;      // as written after "mtllib"
  std::size_t line = 0;  // 1-based
};

// Throws MeshError "<name>:<line>: error: <what is wrong>, in "<the line>""
// for the first bad "v", "vt", "vn", "f", "l" or "p" line. Returns the file
// names the "mtllib" lines give, in order (as tinyobjloader splits them:
// spaces separate names, a backslash escapes the next character).
std::vector<MtlReference> checkObjText(const std::string& text, const std::string& name);

}  // namespace shadelab::meshes::detail

// Framework internals: students need not read this.
#include "shadelab/meshes.h"

#include "bounded_file.h"
#include "obj_check.h"

#include <tiny_obj_loader.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>

namespace shadelab::meshes {
namespace {

namespace fs = std::filesystem;

// An OBJ of 16 MiB is a few hundred thousand triangles, far more than any
// exercise draws; loading one costs a few hundred MB at most (measured in
// docs/isolation.md). A material file holds a few lines per material.
constexpr std::uintmax_t kMaxObjBytes = 16u << 20;
constexpr std::uintmax_t kMaxMtlBytes = 1u << 20;

// tinyobjloader's messages are newline-separated, with blank lines between.
std::string oneLine(const std::string& text) {
  std::string result;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!result.empty() && result.back() != '\n') result += '\n';
    } else {
      result += c;
    }
  }
  if (!result.empty() && result.back() == '\n') result.pop_back();
  for (std::size_t at = result.find('\n'); at != std::string::npos; at = result.find('\n', at)) {
    result.replace(at, 1, "; ");
  }
  return result;
}

Vec3 safeNormalize(Vec3 v) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : Vec3(0, 0, 1);
}

bool hasParentStep(const fs::path& path) {
  for (const auto& part : path)
    if (part == "..") return true;
  return false;
}

// The bytes of `file`, which must be a regular file of at most `limit` bytes
// whose real path (symbolic links followed) lies inside `folder`: a mesh must
// not read /dev/zero, a FIFO or a file elsewhere on the grader's machine.
// `who` starts every message (the file, or the OBJ line naming it).
std::string readInside(const fs::path& file, const fs::path& folder, std::uintmax_t limit, const std::string& who) {
  std::error_code error;
  const fs::path real = fs::canonical(file, error);
  if (error) {
    throw MeshError(who + ": " + (fs::exists(fs::symlink_status(file, error)) ? "a symbolic link that leads nowhere"
                                                                               : std::string("no such file")));
  }
  const fs::path real_folder = fs::canonical(folder, error);
  const fs::path inside = real.lexically_relative(real_folder);
  if (error || inside.empty() || *inside.begin() == "..")
    throw MeshError(who + ": the file lies outside " + folder.string() + " (it is, or passes through, " +
                    "a symbolic link to " + real.string() + "); keep meshes and their .mtl files in that folder");
  try {
    return shadelab::detail::readBoundedFile(real, limit);
  } catch (const shadelab::detail::BoundedReadError& e) {
    throw MeshError(who + ": " + e.what());
  }
}

Vec3 element3(const std::vector<tinyobj::real_t>& values, int index) {
  const auto i = std::size_t(index) * 3;
  return Vec3(values[i], values[i + 1], values[i + 2]);
}

}  // namespace

Mesh loadObj(const std::filesystem::path& file, const std::filesystem::path& allowed_folder) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& what) { throw MeshError(name + ": " + what); };
  const fs::path folder = allowed_folder.empty() ? (file.has_parent_path() ? file.parent_path() : ".") : allowed_folder;

  const std::string obj_text = readInside(file, folder, kMaxObjBytes, name);
  const auto mtl_references = detail::checkObjText(obj_text, name);
  // Materials are parsed (tinyobjloader wants them) but not used: only the
  // first file each mtllib line names that exists is read, as tinyobjloader
  // would, and it must be a small plain file inside the folder too.
  std::string mtl_text;
  bool found = false;
  for (const auto& [mtl, line] : mtl_references) {
    const std::string where = name + ":" + std::to_string(line) + ": error: mtllib \"" + mtl + "\"";
    const fs::path relative(mtl);
    if (relative.is_absolute() || hasParentStep(relative))
      throw MeshError(where + ": a material file must be a relative path inside " + folder.string() +
                      " (no '/' at the start, no '..')");
    const fs::path path = file.parent_path() / relative;
    std::error_code error;
    if (found || !fs::exists(fs::symlink_status(path, error))) continue;  // tinyobjloader warns and goes on
    mtl_text = readInside(path, folder, kMaxMtlBytes, where);
    found = true;
  }

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  // Colors only when every vertex has them; otherwise we fall back to white.
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(obj_text, mtl_text, config)) fail(oneLine(reader.Error()));
  // tinyobjloader reports out-of-range indices only as warnings, and silently
  // drops quads that have them, so those warnings must count as errors here.
  const std::string& warning = reader.Warning();
  if (warning.find("out of bounds") != std::string::npos ||
      warning.find("invalid vertex index") != std::string::npos) {
    fail("index out of range: " + oneLine(warning));
  }

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const int position_count = int(attrib.vertices.size() / 3);
  const int normal_count = int(attrib.normals.size() / 3);
  const int texcoord_count = int(attrib.texcoords.size() / 2);
  const bool has_colors = attrib.colors.size() == attrib.vertices.size();

  const auto checkIndex = [&](int index, int count, bool optional, const char* what) {
    if ((optional && index == -1) || (index >= 0 && index < count)) return;
    fail(std::string("a ") + what + " index is out of range (the file has " +
         std::to_string(count) + ")");
  };

  Mesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> vertex_of;
  std::vector<int> position_of;  // OBJ position index of each mesh vertex
  bool any_texcoord = false;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& idx : shape.mesh.indices) {
      checkIndex(idx.vertex_index, position_count, false, "vertex");
      checkIndex(idx.normal_index, normal_count, true, "normal");
      checkIndex(idx.texcoord_index, texcoord_count, true, "texcoord");
      const std::array<int, 3> key{idx.vertex_index, idx.normal_index, idx.texcoord_index};
      const auto [it, inserted] = vertex_of.try_emplace(key, std::uint32_t(mesh.positions.size()));
      if (inserted) {
        mesh.positions.push_back(element3(attrib.vertices, idx.vertex_index));
        // A zero normal marks "compute me" below.
        mesh.normals.push_back(idx.normal_index >= 0
                                   ? safeNormalize(element3(attrib.normals, idx.normal_index))
                                   : Vec3(0.0f));
        if (idx.texcoord_index >= 0) {
          const auto t = std::size_t(idx.texcoord_index) * 2;
          mesh.texcoords.emplace_back(attrib.texcoords[t], attrib.texcoords[t + 1]);
          any_texcoord = true;
        } else {
          mesh.texcoords.emplace_back(0.0f, 0.0f);
        }
        mesh.colors.push_back(has_colors ? Color4(element3(attrib.colors, idx.vertex_index), 1.0f)
                                         : Color4(1.0f));
        position_of.push_back(idx.vertex_index);
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) fail("no triangles in the file");
  if (!any_texcoord) mesh.texcoords.clear();

  // Smooth normals for vertices the file gave none: the sum of the adjacent
  // faces' cross products (|cross| = 2 * area, hence area weighted), gathered
  // per OBJ position so that uv seams do not split the shading.
  std::vector<Vec3> smooth(std::size_t(position_count), Vec3(0.0f));
  bool needs_smooth = false;
  for (const Vec3& n : mesh.normals) needs_smooth = needs_smooth || n == Vec3(0.0f);
  if (needs_smooth) {
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
      const Vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a],
                                   mesh.positions[c] - mesh.positions[a]);
      for (std::uint32_t v : {a, b, c}) smooth[std::size_t(position_of[v])] += face;
    }
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
      if (mesh.normals[v] == Vec3(0.0f)) {
        mesh.normals[v] = safeNormalize(smooth[std::size_t(position_of[v])]);
      }
    }
  }
  return mesh;
}

}  // namespace shadelab::meshes

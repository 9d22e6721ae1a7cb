// EX2.9 smoothNormals: area-weighted vertex normals.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

std::string meshText(const Mesh& mesh) {
  std::string s = "mesh{positions [";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) s += (i ? ", " : "") + str(mesh.positions[i]);
  s += "], indices [";
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) s += (i ? " " : "") + std::to_string(mesh.indices[i]);
  return s + "]}";
}

// Per vertex: the normalized sum of the unnormalized face normals of its triangles.
std::vector<D3> expectedSmooth(const Mesh& mesh) {
  std::vector<D3> sums(mesh.positions.size(), D3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const D3 p0 = dbl(mesh.positions[i0]);
    const D3 face = glm::cross(dbl(mesh.positions[i1]) - p0, dbl(mesh.positions[i2]) - p0);
    for (std::uint32_t i : {i0, i1, i2}) sums[i] += face;
  }
  for (D3& s : sums) s = normalizedOrZero(s);
  return sums;
}

void expectSmooth(const Ex02Table& ex02, const Mesh& mesh, const std::vector<D3>& stated,
                  const std::string& why) {
  const std::vector<D3> expected = expectedSmooth(mesh);
  ASSERT_EQ(expected.size(), stated.size()) << "test error: " << why;
  for (std::size_t i = 0; i < stated.size(); ++i)
    ASSERT_LE(glm::length(expected[i] - stated[i]), 1e-9) << "test error, vertex " << i << ": " << why;
  const std::vector<Vec3> got = ex02.smoothNormals(mesh);
  ASSERT_EQ(got.size(), mesh.positions.size())
      << "smoothNormals(" << meshText(mesh) << ") returned " << got.size()
      << " normals, expected one per position, " << mesh.positions.size() << " [" << why << "]";
  for (std::size_t i = 0; i < got.size(); ++i)
    expectVecClose(got[i], expected[i], kVectorTol,
                   "smoothNormals(" + meshText(mesh) + ")[" + std::to_string(i) + "]", why);
}

// A tent: the ridge p0-p1 along y at z = 1, a wide right slope to p2 and a
// steep left slope to p3. Face normals (1, 0, 2) (area sqrt5/2) and (-1, 0, 1)
// (area sqrt2/2): area weighting makes the ridge normal (0, 0, 1) exactly; an
// average of the unit face normals would tilt it to (-0.16, 0, 0.99).
Mesh tent() {
  Mesh mesh;
  mesh.positions = {{0, 0, 1}, {0, 1, 1}, {2, 0, 0}, {-1, 0, 0}, {7, 7, 7}};  // p4 unused
  mesh.indices = {0, 2, 1, 0, 1, 3};
  return mesh;
}

EX02_TEST(EX2_9_smoothNormals, TentIsAreaWeighted) {
  const D3 right = normalizedOrZero({1, 0, 2}), left = normalizedOrZero({-1, 0, 1});
  expectSmooth(
      ex02, tent(), {{0, 0, 1}, {0, 0, 1}, right, left, {0, 0, 0}},
      "tent: the ridge gets normalize((1,0,2) + (-1,0,1)) = (0,0,1), each foot its face's normal, the "
      "unused vertex (0,0,0)");
}

EX02_TEST(EX2_9_smoothNormals, UnusedVerticesAndSize) {
  Mesh mesh = tent();
  mesh.positions.insert(mesh.positions.begin(), Vec3(5, 5, 5));  // a new unused vertex 0
  for (std::uint32_t& i : mesh.indices) ++i;
  mesh.positions.push_back({1, 2, 3});
  const D3 right = normalizedOrZero({1, 0, 2}), left = normalizedOrZero({-1, 0, 1});
  expectSmooth(ex02, mesh, {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, right, left, {0, 0, 0}, {0, 0, 0}},
               "unused vertices 0, 5 and 6 get (0, 0, 0)");
  Mesh empty;
  empty.positions = {{0, 0, 0}, {1, 0, 0}};
  expectSmooth(ex02, empty, {{0, 0, 0}, {0, 0, 0}}, "no triangles: every vertex unused");
  const std::vector<Vec3> none = ex02.smoothNormals(Mesh{});
  EXPECT_TRUE(none.empty()) << "smoothNormals(empty mesh) returned " << none.size() << " normals, expected 0";
}

EX02_TEST(EX2_9_smoothNormals, OctahedronVerticesPointOutward) {
  // 8 counter-clockwise (outward) faces; by symmetry each vertex normal is its position.
  Mesh mesh;
  mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  std::vector<D3> outward;
  for (const Vec3& p : mesh.positions) outward.push_back(dbl(p));
  expectSmooth(ex02, mesh, outward, "octahedron: each vertex normal is its direction from the centre");
}

EX02_TEST(EX2_9_smoothNormals, SharedVertexOfUnequalTriangles) {
  // A fan around vertex 0 of triangles of very different areas and tilts.
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {10, 0, 1}, {0, 10, 2}, {-0.1f, 0, 0.5f}, {0, -3, -1}};
  mesh.indices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1};
  expectSmooth(ex02, mesh, expectedSmooth(mesh), "fan of unequal triangles: area-weighted sum");
}

}  // namespace
}  // namespace shadelab::lighting_test

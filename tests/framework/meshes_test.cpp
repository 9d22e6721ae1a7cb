// Tests of the mesh generators and the OBJ loader.
#include "shadelab/meshes.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::meshes {
namespace {

constexpr double kPi = std::numbers::pi;

std::string str(Vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

// Every primitive as triangles; quads and polygons are convex, so a fan is exact.
std::vector<std::array<std::uint32_t, 3>> triangles(const Mesh& mesh) {
  std::vector<std::array<std::uint32_t, 3>> result;
  const std::size_t n = mesh.verticesPerPrimitive();
  for (std::size_t p = 0; p + n <= mesh.indices.size() && n >= 3; p += n) {
    for (std::size_t k = 1; k + 1 < n; ++k) {
      result.push_back({mesh.indices[p], mesh.indices[p + k], mesh.indices[p + k + 1]});
    }
  }
  return result;
}

glm::dvec3 faceCross(const Mesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
  return glm::cross(b - a, c - a);
}

// Divergence theorem: the volume is the sum of the signed tetrahedra to the origin.
double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (const auto& t : triangles(mesh)) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

double area(const Mesh& mesh) {
  double sum = 0.0;
  for (const auto& t : triangles(mesh)) sum += glm::length(faceCross(mesh, t)) / 2.0;
  return sum;
}

// What every mesh must satisfy; `what` names the mesh in each failure.
void expectWellFormed(const Mesh& mesh, const std::string& what, bool texcoords_in_unit = true) {
  const std::size_t n = mesh.positions.size();
  ASSERT_GT(n, 0u) << what << ": expected vertices";
  ASSERT_EQ(mesh.normals.size(), n) << what << ": expected one normal per position";
  ASSERT_EQ(mesh.colors.size(), n) << what << ": expected one color per position";
  ASSERT_TRUE(mesh.texcoords.empty() || mesh.texcoords.size() == n)
      << what << ": expected no texcoords or one per position, got " << mesh.texcoords.size();
  ASSERT_FALSE(mesh.indices.empty()) << what << ": expected indices";
  EXPECT_EQ(mesh.indices.size() % mesh.verticesPerPrimitive(), 0u)
      << what << ": expected whole primitives of " << mesh.verticesPerPrimitive();
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    ASSERT_LT(mesh.indices[i], n) << what << ": index #" << i << " expected < " << n;
  }
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_NEAR(glm::length(mesh.normals[v]), 1.0, 1e-5)
        << what << ": normal of vertex " << v << " " << str(mesh.normals[v])
        << " expected unit length";
  }
  if (texcoords_in_unit) {
    for (std::size_t v = 0; v < mesh.texcoords.size(); ++v) {
      const Vec2 uv = mesh.texcoords[v];
      EXPECT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1)
          << what << ": texcoord of vertex " << v << " (" << uv.x << ", " << uv.y
          << ") expected in [0,1]^2";
    }
  }
  for (const auto& t : triangles(mesh)) {
    const glm::dvec3 face = faceCross(mesh, t);
    // Degenerate triangles (e.g. at sphere poles) should have been left out.
    ASSERT_GT(glm::length(face), 1e-9) << what << ": degenerate triangle " << t[0] << ", "
                                       << t[1] << ", " << t[2] << " expected to be omitted";
    for (std::uint32_t v : t) {
      EXPECT_GT(glm::dot(face, glm::dvec3(mesh.normals[v])), 0.0)
          << what << ": triangle " << t[0] << ", " << t[1] << ", " << t[2]
          << " expected counter-clockwise seen along the normal of vertex " << v << " "
          << str(mesh.normals[v]);
    }
  }
}

void expectAllWhite(const Mesh& mesh, const std::string& what) {
  for (std::size_t v = 0; v < mesh.colors.size(); ++v) {
    EXPECT_EQ(mesh.colors[v], Color4(1.0f))
        << what << ": color of vertex " << v << " expected white (1,1,1,1)";
  }
}

void expectCounts(const Mesh& mesh, const std::string& what, PrimitiveKind kind,
                  std::size_t vertices, std::size_t indices) {
  EXPECT_EQ(mesh.primitive, kind) << what << ": primitive kind";
  EXPECT_EQ(mesh.positions.size(), vertices) << what << ": vertex count";
  EXPECT_EQ(mesh.indices.size(), indices) << what << ": index count";
  EXPECT_EQ(mesh.texcoords.size(), vertices) << what << ": texcoord count";
}

void expectPlanarPlusZ(const Mesh& mesh, const std::string& what) {
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    EXPECT_EQ(mesh.positions[v].z, 0.0f) << what << ": vertex " << v << " expected in z = 0";
    EXPECT_EQ(mesh.normals[v], Vec3(0, 0, 1)) << what << ": normal of vertex " << v
                                              << " " << str(mesh.normals[v]) << " expected +z";
  }
}

void expectInvalid(const std::function<Mesh()>& make, const std::string& call,
                   const std::string& argument, const std::string& range) {
  try {
    make();
    ADD_FAILURE() << call << ": expected std::invalid_argument naming " << argument;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(argument), std::string::npos)
        << call << ": message \"" << e.what() << "\" expected to name " << argument;
    EXPECT_NE(std::string(e.what()).find(range), std::string::npos)
        << call << ": message \"" << e.what() << "\" expected to give the accepted range "
        << range;
  }
}

TEST(MeshGenerators, Parallelogram) {
  const Mesh m = parallelogram();
  expectCounts(m, "parallelogram()", PrimitiveKind::Quads, 4, 4);
  expectWellFormed(m, "parallelogram()");
  expectAllWhite(m, "parallelogram()");
  expectPlanarPlusZ(m, "parallelogram()");
  const Vec3 expected[] = {{0, 0, 0}, {1, 0, 0}, {1.5f, 1.118f, 0}, {0.5f, 1.118f, 0}};
  for (std::uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.positions[m.indices[i]], expected[i])
        << "parallelogram(): corner " << i << " expected " << str(expected[i]);
  }
}

TEST(MeshGenerators, Triangle) {
  const Mesh m = triangle();
  expectCounts(m, "triangle()", PrimitiveKind::Triangles, 3, 3);
  expectWellFormed(m, "triangle()");
  expectAllWhite(m, "triangle()");
  expectPlanarPlusZ(m, "triangle()");
  EXPECT_NEAR(area(m), 2.0, 1e-6) << "triangle(): area expected 2";
}

TEST(MeshGenerators, Quad) {
  const Mesh m = quad();
  expectCounts(m, "quad()", PrimitiveKind::Quads, 4, 4);
  expectWellFormed(m, "quad()");
  expectAllWhite(m, "quad()");
  expectPlanarPlusZ(m, "quad()");
  EXPECT_NEAR(area(m), 4.0, 1e-6) << "quad(): area expected 4";
  for (std::size_t v = 0; v < 4; ++v) {
    const Vec2 expected = (Vec2(m.positions[v]) + 1.0f) * 0.5f;
    EXPECT_EQ(m.texcoords[v], expected) << "quad(): uv of vertex " << v << " at "
                                        << str(m.positions[v]) << " expected (" << expected.x
                                        << ", " << expected.y << ")";
  }
}

TEST(MeshGenerators, Polygon) {
  for (int sides : {3, 5, 12}) {
    const std::string what = "polygon(" + std::to_string(sides) + ")";
    const Mesh m = polygon(sides);
    expectCounts(m, what, PrimitiveKind::Polygon, std::size_t(sides), std::size_t(sides));
    EXPECT_EQ(m.primitiveCount(), 1u) << what << ": expected one primitive";
    expectWellFormed(m, what);
    expectAllWhite(m, what);
    expectPlanarPlusZ(m, what);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      EXPECT_NEAR(glm::length(m.positions[v]), 1.0, 1e-6)
          << what << ": vertex " << v << " expected at radius 1";
    }
    const double expected = sides / 2.0 * std::sin(2 * kPi / sides);
    EXPECT_NEAR(area(m), expected, 1e-5) << what << ": area expected " << expected;
  }
}

TEST(MeshGenerators, Cube) {
  const Mesh m = cube();
  expectCounts(m, "cube()", PrimitiveKind::Triangles, 24, 36);
  expectWellFormed(m, "cube()");
  expectAllWhite(m, "cube()");
  EXPECT_NEAR(signedVolume(m), 8.0, 1e-5) << "cube(): signed volume expected 8";
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 p = m.positions[v];
    EXPECT_TRUE(glm::all(glm::equal(glm::abs(p), Vec3(1.0f))))
        << "cube(): vertex " << v << " " << str(p) << " expected a corner of [-1,1]^3";
    EXPECT_EQ(glm::dot(p, m.normals[v]), 1.0f)
        << "cube(): vertex " << v << " " << str(p) << " expected on the face of its normal "
        << str(m.normals[v]);
  }
}

TEST(MeshGenerators, UvSphereCounts) {
  for (auto [stacks, slices] : {std::pair{4, 8}, {2, 3}, {7, 5}}) {
    const std::string what =
        "uvSphere(" + std::to_string(stacks) + ", " + std::to_string(slices) + ")";
    const Mesh m = uvSphere(stacks, slices);
    // Pole bands have one triangle per slice, the others two.
    expectCounts(m, what, PrimitiveKind::Triangles, std::size_t((stacks + 1) * (slices + 1)),
                 std::size_t(3 * 2 * (stacks - 1) * slices));
    expectWellFormed(m, what);
    expectAllWhite(m, what);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      const Vec3 p = m.positions[v];
      EXPECT_NEAR(glm::length(p), 1.0, 1e-6) << what << ": vertex " << v << " expected on r = 1";
      EXPECT_NEAR(glm::distance(p, m.normals[v]), 0.0, 1e-6)
          << what << ": normal of vertex " << v << " expected to equal its position";
      // v runs from the south pole (0) to the north pole (1).
      EXPECT_NEAR(p.z, -std::cos(kPi * m.texcoords[v].y), 1e-6)
          << what << ": vertex " << v << " with v = " << m.texcoords[v].y
          << " expected at z = -cos(pi v)";
    }
    EXPECT_GT(signedVolume(m), 0.0) << what << ": signed volume expected positive";
  }
}

TEST(MeshGenerators, UvSphereVolume) {
  const Mesh m = uvSphere(64, 128);
  expectWellFormed(m, "uvSphere(64, 128)");
  const double expected = 4.0 / 3.0 * kPi;
  EXPECT_NEAR(signedVolume(m), expected, 0.01 * expected)
      << "uvSphere(64, 128): signed volume expected 4/3 pi within 1%";
}

TEST(MeshGenerators, Plane) {
  const Mesh m = plane(3, 2);
  expectCounts(m, "plane(3, 2)", PrimitiveKind::Triangles, 12, 36);
  expectWellFormed(m, "plane(3, 2)");
  expectAllWhite(m, "plane(3, 2)");
  expectPlanarPlusZ(m, "plane(3, 2)");
  EXPECT_NEAR(area(m), 4.0, 1e-5) << "plane(3, 2): area expected 4";
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec2 expected = (Vec2(m.positions[v]) + 1.0f) * 0.5f;
    EXPECT_NEAR(glm::distance(m.texcoords[v], expected), 0.0, 1e-6)
        << "plane(3, 2): uv of vertex " << v << " expected (" << expected.x << ", "
        << expected.y << ")";
  }
  const Mesh single = plane(1, 1);
  expectCounts(single, "plane(1, 1)", PrimitiveKind::Triangles, 4, 6);
}

TEST(MeshGenerators, Torus) {
  const Mesh m = torus(2.0f, 0.5f, 8, 6);
  expectCounts(m, "torus(2, 0.5, 8, 6)", PrimitiveKind::Triangles, 9 * 7, 3 * 2 * 8 * 6);
  expectWellFormed(m, "torus(2, 0.5, 8, 6)");
  expectAllWhite(m, "torus(2, 0.5, 8, 6)");
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 p = m.positions[v];
    const Vec3 center = glm::normalize(Vec3(p.x, p.y, 0.0f)) * 2.0f;
    EXPECT_NEAR(glm::distance(p, center), 0.5, 1e-5)
        << "torus(2, 0.5, 8, 6): vertex " << v << " " << str(p)
        << " expected 0.5 from the core circle";
    EXPECT_NEAR(glm::distance(center + 0.5f * m.normals[v], p), 0.0, 1e-5)
        << "torus(2, 0.5, 8, 6): normal of vertex " << v << " expected to point away from the core";
  }
  const Mesh fine = torus(2.0f, 0.5f, 64, 64);
  expectWellFormed(fine, "torus(2, 0.5, 64, 64)");
  const double expected = 2.0 * kPi * kPi * 2.0 * 0.5 * 0.5;
  EXPECT_NEAR(signedVolume(fine), expected, 0.01 * expected)
      << "torus(2, 0.5, 64, 64): signed volume expected 2 pi^2 R r^2 = " << expected
      << " within 1%";
}

TEST(MeshGenerators, InvalidArgumentsThrow) {
  expectInvalid([] { return polygon(2); }, "polygon(2)", "sides", "[3, ");
  expectInvalid([] { return polygon(-1); }, "polygon(-1)", "sides", "[3, ");
  expectInvalid([] { return polygon(1 << 20); }, "polygon(1 << 20)", "sides", "[3, ");
  expectInvalid([] { return uvSphere(1, 8); }, "uvSphere(1, 8)", "stacks", "[2, ");
  expectInvalid([] { return uvSphere(4, 2); }, "uvSphere(4, 2)", "slices", "[3, ");
  expectInvalid([] { return plane(0, 1); }, "plane(0, 1)", "nx", "[1, ");
  expectInvalid([] { return plane(1, 0); }, "plane(1, 0)", "ny", "[1, ");
  expectInvalid([] { return torus(2, 0.5f, 2, 8); }, "torus(2, 0.5, 2, 8)", "rings", "[3, ");
  expectInvalid([] { return torus(2, 0.5f, 8, 2); }, "torus(2, 0.5, 8, 2)", "sides", "[3, ");
  const std::string radii = "major_radius > minor_radius > 0";
  expectInvalid([] { return torus(1, 2, 8, 8); }, "torus(1, 2, 8, 8)", "minor_radius", radii);
  expectInvalid([] { return torus(2, 0, 8, 8); }, "torus(2, 0, 8, 8)", "minor_radius", radii);
  expectInvalid([] { return torus(2, std::nanf(""), 8, 8); }, "torus(2, NaN, 8, 8)",
                "minor_radius", radii);
  expectInvalid([] { return torus(INFINITY, 1, 8, 8); }, "torus(inf, 1, 8, 8)", "major_radius",
                radii);
}

// ---------------------------------------------------------------------------

class ObjLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() /
           ("shadelab_meshes_test_" + std::string(info->name()) + "_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "_" +
            std::to_string(random()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  // Expects loadObj(file) to throw a MeshError whose message starts with the
  // file and contains `expected`.
  void expectError(const std::filesystem::path& file, const std::string& expected) {
    try {
      loadObj(file);
      ADD_FAILURE() << file << ": expected MeshError containing \"" << expected << "\"";
    } catch (const MeshError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file.string(), 0), 0u)
          << file << ": message \"" << message << "\" expected to start with the file";
      EXPECT_NE(message.find(expected), std::string::npos)
          << file << ": message \"" << message << "\" expected to contain \"" << expected << "\"";
    }
  }

  std::filesystem::path dir_;
};

constexpr const char* kCubeObj = R"(# cube [-1,1]^3 with face normals
v -1 -1 -1
v  1 -1 -1
v  1  1 -1
v -1  1 -1
v -1 -1  1
v  1 -1  1
v  1  1  1
v -1  1  1
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
f 1//1 4//1 3//1 2//1
f 5//2 6//2 7//2 8//2
f 1//3 2//3 6//3 5//3
f 4//4 8//4 7//4 3//4
f 1//5 5//5 8//5 4//5
f 2//6 3//6 7//6 6//6
)";

TEST_F(ObjLoader, CubeWithNormals) {
  const auto file = write("cube.obj", kCubeObj);
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  expectAllWhite(m, file.string());
  // Each (position, normal) pair occurs once per face: 6 faces * 4 corners.
  EXPECT_EQ(m.positions.size(), 24u) << file << ": vertices after de-duplication";
  EXPECT_EQ(m.indices.size(), 36u) << file << ": expected 12 triangles";
  EXPECT_EQ(m.primitive, PrimitiveKind::Triangles) << file;
  EXPECT_TRUE(m.texcoords.empty()) << file << ": expected no texcoords";
  EXPECT_NEAR(signedVolume(m), 8.0, 1e-5) << file << ": signed volume expected 8";
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_EQ(glm::dot(m.positions[v], m.normals[v]), 1.0f)
        << file << ": vertex " << v << " " << str(m.positions[v])
        << " expected on the face of its file normal " << str(m.normals[v]);
  }
}

TEST_F(ObjLoader, TriangleWithoutNormalsGetsComputedNormal) {
  const auto file = write("triangle.obj", "v 0 0 0\nv 2 0 0\nv 0 3 0\nf 1 2 3\n");
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  ASSERT_EQ(m.positions.size(), 3u) << file << ": vertex count";
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_NEAR(glm::distance(m.normals[v], Vec3(0, 0, 1)), 0.0, 1e-6)
        << file << ": computed normal of vertex " << v << " " << str(m.normals[v])
        << " expected (0, 0, 1)";
  }
}

TEST_F(ObjLoader, ComputedNormalsAreAreaWeighted) {
  // Face A (area 2, normal +z) and face B (area 1, normal +x) share the edge 1-3.
  const auto file = write("tent.obj",
                          "v 0 0 0\nv 4 0 0\nv 0 1 0\nv 0 0 2\n"
                          "f 1 2 3\nf 1 3 4\n");
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  ASSERT_EQ(m.positions.size(), 4u) << file << ": vertex count";
  const Vec3 shared = glm::normalize(Vec3(1, 0, 2));
  for (std::size_t v = 0; v < 4; ++v) {
    const Vec3 p = m.positions[v];
    const Vec3 expected = p == Vec3(4, 0, 0)   ? Vec3(0, 0, 1)
                          : p == Vec3(0, 0, 2) ? Vec3(1, 0, 0)
                                               : shared;
    EXPECT_NEAR(glm::distance(m.normals[v], expected), 0.0, 1e-6)
        << file << ": computed normal at " << str(p) << " is " << str(m.normals[v])
        << ", expected " << str(expected);
  }
}

TEST_F(ObjLoader, QuadAndHexagonFacesAreTriangulated) {
  const auto file = write("faces.obj",
                          "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                          "f 1/1 2/2 3/3 4/4\n"
                          "v 3 0 0\nv 3.5 -0.8 0\nv 4.5 -0.8 0\nv 5 0 0\nv 4.5 0.8 0\nv 3.5 0.8 0\n"
                          "f 5 6 7 8 9 10\n");
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  EXPECT_EQ(m.primitive, PrimitiveKind::Triangles) << file;
  EXPECT_EQ(m.positions.size(), 10u) << file << ": vertex count";
  EXPECT_EQ(m.indices.size(), 3u * (2 + 4)) << file << ": expected 2 + 4 triangles";
  ASSERT_EQ(m.texcoords.size(), 10u) << file << ": texcoord count";
  for (std::size_t v = 0; v < 4; ++v) {
    const Vec2 expected = (Vec2(m.positions[v]) + 1.0f) * 0.5f;
    EXPECT_EQ(m.texcoords[v], expected) << file << ": uv of vertex " << v << " expected ("
                                        << expected.x << ", " << expected.y << ")";
  }
  EXPECT_NEAR(area(m), 4.0 + 2.4, 1e-5) << file << ": area expected 4 + 2.4";
}

TEST_F(ObjLoader, SharedVerticesAreDeduplicated) {
  const auto file = write("strip.obj",
                          "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                          "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n");
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  EXPECT_EQ(m.positions.size(), 4u) << file << ": expected 4 distinct vertices";
  EXPECT_EQ(m.indices.size(), 6u) << file << ": index count";
}

TEST_F(ObjLoader, VertexColors) {
  const auto file = write("colored.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  const Mesh m = loadObj(file);
  expectWellFormed(m, file.string());
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 p = m.positions[v];
    const Color4 expected = p.x == 1 ? Color4(0, 1, 0, 1) : p.y == 1 ? Color4(0, 0, 1, 1)
                                                                     : Color4(1, 0, 0, 1);
    EXPECT_EQ(m.colors[v], expected) << file << ": color of vertex at " << str(p);
  }
}

TEST_F(ObjLoader, UnknownStatementsAreIgnored) {
  // tinyobjloader skips statements it does not know; that is not an error.
  const auto file =
      write("extra.obj", "o thing\nfrobnicate 1 2\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Mesh m = loadObj(file);
  EXPECT_EQ(m.indices.size(), 3u) << file << ": expected one triangle";
}

TEST_F(ObjLoader, IndexOutOfRangeThrows) {
  expectError(write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of");
  expectError(write("bad_quad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 7\n"), "out of");
  expectError(write("bad_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//5\n"),
              "out of");
  expectError(write("bad_relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n"), "out of");
}

TEST_F(ObjLoader, GarbageFaceThrowsWithLine) {
  expectError(write("garbage.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf one two three\n"),
              "garbage.obj:4: error: \"one\" is not a vertex reference");
  expectError(write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 0 1 2\n"), "zero.obj:5: error: \"0\": OBJ counts vertices from 1");
}

TEST_F(ObjLoader, EmptyMeshThrows) {
  expectError(write("empty.obj", "# nothing here\n"), "no triangles");
  expectError(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles");
}

TEST_F(ObjLoader, MissingFileThrows) {
  const auto file = dir_ / "does_not_exist.obj";
  expectError(file, "does_not_exist.obj");
}

// ---- what tinyobjloader would have read as zeros or skipped -------------------------

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST_F(ObjLoader, MalformedNumbersAreErrorsWithTheirLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"v a b c", ":4: error: \"a\" is not a number, in \"v a b c\""},
      {"v 1 2", ":4: error: \"v\" needs x y z (optionally w, or a colour r g b); it has 2 numbers"},
      {"v 1 2 3 4 5", "it has 5 numbers"},
      {"v 1 2 3 1 1 1 1", "it has 7 numbers"},
      {"vt x y", ":4: error: \"x\" is not a number"},
      {"vt", ":4: error: \"vt\" needs u [v [w]]; it has 0 numbers"},
      {"vn", ":4: error: \"vn\" needs x y z; it has 0 numbers"},
      {"vn 0 0", "it has 2 numbers"},
      {"v nan 0 0", ":4: error: \"nan\" is not a finite number"},
      {"v 0 inf 0", "\"inf\" is not a finite number"},
      {"vn 0 0 -Infinity", "\"-Infinity\" is not a finite number"},
      {"v 0 0 1e39", "\"1e39\" does not fit in a float"},
      {"v 0 0 1e999", "\"1e999\" does not fit in a float"},
      {"v 0x10 0 0", "\"0x10\" is not a number"},
      {"v 1,5 0 0", "\"1,5\" is not a number"},
      {"v 0 0 0\x01", "\"0\x01\" is not a number, in \"v 0 0 0\\x01\""},
  };
  for (const auto& [line, expected] : cases) {
    const auto file = write("bad.obj", std::string(kTriangle) + line + "\nf 1 2 3\n");
    expectError(file, expected);
  }
}

TEST_F(ObjLoader, FacesNeedThreeWellFormedReferences) {
  const std::pair<std::string, std::string> cases[] = {
      {"f", ":4: error: a face (\"f\") needs at least 3 vertices; it has 0"},
      {"f 1 2", "it has 2"},
      {"f 1/x 2 3", "\"1/x\" is not a vertex reference"},
      {"f 1/2/3/4 2 3", "\"1/2/3/4\" is not a vertex reference"},
      {"f 1/ 2 3", "\"1/\" is not a vertex reference"},
      {"f 1 2 3.5", "\"3.5\" is not a vertex reference"},
      {"f 1 2 99999999999", "\"99999999999\": the index is too large"},
      {"l 1", "a line (\"l\") needs at least 2 vertices"},
      {"p", "a point list (\"p\") needs at least 1 vertex"},
  };
  for (const auto& [line, expected] : cases) expectError(write("bad.obj", std::string(kTriangle) + line + "\n"), expected);
}

TEST_F(ObjLoader, ValidSpellingsStillLoadAsBefore) {
  // CRLF and lone CR line ends, tabs, '+' signs, exponents, comments after the
  // numbers, w and colours, every reference form, negative indices, a missing
  // material file (tinyobjloader only warns): all as tinyobjloader reads them.
  const auto file = write("ok.obj",
                          "# header\r\nmtllib missing.mtl\r\nv\t+0 0 0\r\nv 1e0 0 0 1\rv 0 1.0 0 # top\n"
                          "vt 0 0\nvt 1\nvt 0 1 0\nvn 0 0 +1\n"
                          "f 1/1/1 2/2/1 3/3/1\nf -3//1 -2//1 -1//1\nf 1/1 2/2 3/3\nl 1 2\np 1\n");
  const Mesh m = loadObj(file);
  EXPECT_EQ(m.indices.size(), 9u);
  EXPECT_EQ(m.positions.at(1), Vec3(1, 0, 0));
  EXPECT_EQ(m.positions.at(2), Vec3(0, 1, 0));
  // The line numbers count \r\n, \r and \n alike, as tinyobjloader's do.
  expectError(write("crlf.obj", "v 0 0 0\r\nv 1 0 0\rv 0 1 0\nv bad 0 0\n"), "crlf.obj:4: error:");
}

TEST_F(ObjLoader, FilesMustBeSmallPlainFilesInsideTheFolder) {
  // A FIFO (would block), a link to /dev/zero (endless), a link out of the
  // folder, a file over 16 MiB (sparse, so the test writes nothing).
  const auto fifo = dir_ / "fifo.obj";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectError(fifo, "fifo.obj: not a regular file");
  std::filesystem::create_symlink("/dev/zero", dir_ / "zero.obj");
  expectError(dir_ / "zero.obj", "lies outside");
  const auto big = dir_ / "big.obj";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, (16u << 20) + 1);
  expectError(big, "big.obj: the file is larger than 16 MiB");
  // The scene's folder is the bound, not the OBJ's own folder.
  const auto sub = dir_ / "models";
  std::filesystem::create_directories(sub);
  std::ofstream(sub / "tri.obj") << kTriangle << "f 1 2 3\n";
  EXPECT_EQ(loadObj(sub / "tri.obj", dir_).positions.size(), 3u);
  write("tri.obj", std::string(kTriangle) + "f 1 2 3\n");
  try {
    loadObj(dir_ / "tri.obj", sub);
    ADD_FAILURE() << "an OBJ outside the allowed folder loaded";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("lies outside " + sub.string()), std::string::npos) << e.what();
  }
}

TEST_F(ObjLoader, MaterialFilesMustBeSmallPlainFilesInsideTheFolder) {
  const auto outside = dir_.parent_path() / (dir_.filename().string() + "_outside.mtl");
  std::ofstream(outside) << "newmtl x\nKd 1 0 0\n";
  std::filesystem::create_symlink(outside, dir_ / "link.mtl");
  ASSERT_EQ(mkfifo((dir_ / "fifo.mtl").c_str(), 0600), 0);
  std::ofstream(dir_ / "big.mtl").close();
  std::filesystem::resize_file(dir_ / "big.mtl", (1u << 20) + 1);
  const std::pair<std::string, std::string> cases[] = {
      {"mtllib /dev/zero", "m.obj:1: error: mtllib \"/dev/zero\": a material file must be a relative path"},
      {"mtllib ../../etc/passwd", "mtllib \"../../etc/passwd\": a material file must be a relative path"},
      {"mtllib link.mtl", "m.obj:1: error: mtllib \"link.mtl\": the file lies outside"},
      {"mtllib fifo.mtl", "mtllib \"fifo.mtl\": not a regular file"},
      {"mtllib big.mtl", "mtllib \"big.mtl\": the file is larger than 1 MiB"},
      {"mtllib missing.mtl ../x.mtl", "mtllib \"../x.mtl\": a material file must be a relative path"},
  };
  for (const auto& [line, expected] : cases) {
    const auto file = write("m.obj", line + "\n" + kTriangle + "f 1 2 3\n");
    expectError(file, expected);
  }
  std::filesystem::remove(outside);
  // A plain material file inside: read, and the mesh is the same as without it.
  std::ofstream(dir_ / "good.mtl") << "newmtl red\nKd 1 0 0\n";
  const Mesh with = loadObj(write("with.obj", std::string("mtllib good.mtl\nusemtl red\n") + kTriangle + "f 1 2 3\n"));
  const Mesh without = loadObj(write("without.obj", std::string(kTriangle) + "f 1 2 3\n"));
  EXPECT_EQ(with.positions, without.positions);
  EXPECT_EQ(with.indices, without.indices);
}

}  // namespace
}  // namespace shadelab::meshes

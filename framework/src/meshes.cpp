// Framework internals: students need not read this.
#include "shadelab/meshes.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <string>

namespace shadelab::meshes {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Keeps vertex counts (and the int arithmetic computing them) far from the
// 32-bit index limit.
constexpr int kMaxCount = 4096;

void checkCount(const char* function, const char* name, int value, int min) {
  if (value < min || value > kMaxCount) {
    throw std::invalid_argument("shadelab::meshes::" + std::string(function) + ": " + name +
                                " must be in [" + std::to_string(min) + ", " +
                                std::to_string(kMaxCount) + "], got " +
                                std::to_string(value));
  }
}

void addVertex(Mesh& mesh, Vec3 position, Vec3 normal, Vec2 uv) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  mesh.texcoords.push_back(uv);
  mesh.colors.emplace_back(1.0f, 1.0f, 1.0f, 1.0f);
}

// A flat primitive in z = 0 facing +z; uv maps [-1,1]^2 onto [0,1]^2.
Mesh flat(PrimitiveKind kind, std::initializer_list<Vec2> corners) {
  Mesh mesh;
  mesh.primitive = kind;
  for (Vec2 p : corners) addVertex(mesh, Vec3(p, 0.0f), Vec3(0, 0, 1), (p + 1.0f) * 0.5f);
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) mesh.indices.push_back(i);
  return mesh;
}

struct SurfacePoint {
  Vec3 position;
  Vec3 normal;
};

// Samples surface(u, v) on an (nu+1) x (nv+1) grid (seam vertices duplicated so
// texcoords need not wrap). Every surface passed here has d/du x d/dv pointing
// outward, which makes (a, b, c), (a, c, d) counter-clockwise from outside.
// With `poles`, rows v = 0 and v = 1 collapse to a point, so the triangle of
// each cell there that has two vertices at the pole is dropped.
template <class Surface>
Mesh grid(int nu, int nv, bool poles, Surface surface) {
  Mesh mesh;
  for (int i = 0; i <= nv; ++i) {
    for (int j = 0; j <= nu; ++j) {
      const Vec2 uv(float(j) / float(nu), float(i) / float(nv));
      const SurfacePoint p = surface(uv.x, uv.y);
      addVertex(mesh, p.position, p.normal, uv);
    }
  }
  const auto index = [nu](int i, int j) { return std::uint32_t(i * (nu + 1) + j); };
  for (int i = 0; i < nv; ++i) {
    for (int j = 0; j < nu; ++j) {
      const std::uint32_t a = index(i, j), b = index(i, j + 1);
      const std::uint32_t c = index(i + 1, j + 1), d = index(i + 1, j);
      if (!(poles && i == 0)) mesh.indices.insert(mesh.indices.end(), {a, b, c});
      if (!(poles && i == nv - 1)) mesh.indices.insert(mesh.indices.end(), {a, c, d});
    }
  }
  return mesh;
}

}  // namespace

Mesh parallelogram() {
  Mesh mesh;
  mesh.primitive = PrimitiveKind::Quads;
  // uv follows the parallelogram's edges so a texture is sheared with it.
  const Vec3 p[] = {{0, 0, 0}, {1, 0, 0}, {1.5f, 1.118f, 0}, {0.5f, 1.118f, 0}};
  const Vec2 uv[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (std::uint32_t i = 0; i < 4; ++i) {
    addVertex(mesh, p[i], Vec3(0, 0, 1), uv[i]);
    mesh.indices.push_back(i);
  }
  return mesh;
}

Mesh triangle() { return flat(PrimitiveKind::Triangles, {{-1, -1}, {1, -1}, {0, 1}}); }

Mesh quad() { return flat(PrimitiveKind::Quads, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}); }

Mesh polygon(int sides) {
  checkCount("polygon", "sides", sides, 3);
  Mesh mesh;
  mesh.primitive = PrimitiveKind::Polygon;
  for (int k = 0; k < sides; ++k) {
    const float angle = 2.0f * kPi * float(k) / float(sides);
    const Vec2 p(std::cos(angle), std::sin(angle));
    addVertex(mesh, Vec3(p, 0.0f), Vec3(0, 0, 1), (p + 1.0f) * 0.5f);
    mesh.indices.push_back(std::uint32_t(k));
  }
  return mesh;
}

Mesh cube() {
  // Per face: the normal n and in-face axes u, v with u x v = n, so corners
  // taken in (u, v) order (0,0), (1,0), (1,1), (0,1) are counter-clockwise.
  struct Face {
    Vec3 n, u, v;
  };
  const Face faces[] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const Vec2 corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Mesh mesh;
  for (const Face& f : faces) {
    const auto base = std::uint32_t(mesh.positions.size());
    for (Vec2 c : corners) {
      addVertex(mesh, f.n + (2.0f * c.x - 1.0f) * f.u + (2.0f * c.y - 1.0f) * f.v, f.n, c);
    }
    mesh.indices.insert(mesh.indices.end(),
                        {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

Mesh uvSphere(int stacks, int slices) {
  checkCount("uvSphere", "stacks", stacks, 2);
  checkCount("uvSphere", "slices", slices, 3);
  return grid(slices, stacks, true, [](float u, float v) {
    const float longitude = 2.0f * kPi * u;
    const float latitude = kPi * (v - 0.5f);
    // Exact poles: cos(+-pi/2) in float is not quite 0.
    const float ring = (v == 0.0f || v == 1.0f) ? 0.0f : std::cos(latitude);
    const float z = v == 0.0f ? -1.0f : v == 1.0f ? 1.0f : std::sin(latitude);
    const Vec3 p(ring * std::cos(longitude), ring * std::sin(longitude), z);
    return SurfacePoint{p, p};
  });
}

Mesh plane(int nx, int ny) {
  checkCount("plane", "nx", nx, 1);
  checkCount("plane", "ny", ny, 1);
  return grid(nx, ny, false, [](float u, float v) {
    return SurfacePoint{Vec3(2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f), Vec3(0, 0, 1)};
  });
}

Mesh torus(float major_radius, float minor_radius, int rings, int sides) {
  if (!std::isfinite(major_radius) || !std::isfinite(minor_radius) || !(minor_radius > 0.0f) ||
      !(major_radius > minor_radius)) {
    throw std::invalid_argument(
        "shadelab::meshes::torus: radii must be finite with major_radius > minor_radius > 0, got "
        "major_radius " +
        std::to_string(major_radius) + ", minor_radius " + std::to_string(minor_radius));
  }
  checkCount("torus", "rings", rings, 3);
  checkCount("torus", "sides", sides, 3);
  return grid(rings, sides, false, [=](float u, float v) {
    const float phi = 2.0f * kPi * u;    // around the z axis
    const float theta = 2.0f * kPi * v;  // around the tube
    const Vec3 n(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                 std::sin(theta));
    const Vec3 center(major_radius * std::cos(phi), major_radius * std::sin(phi), 0.0f);
    return SurfacePoint{center + minor_radius * n, n};
  });
}

}  // namespace shadelab::meshes

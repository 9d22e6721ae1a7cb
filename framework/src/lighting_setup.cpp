// Framework internals: students need not read this.
#include "lighting_setup.h"

#include "shadelab/student_error.h"

#include <cmath>

namespace shadelab::detail {

namespace {

Mesh unshared(const Mesh& mesh) {
  Mesh out;
  out.primitive = mesh.primitive;
  for (std::uint32_t i : mesh.indices) {
    out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
    out.positions.push_back(mesh.positions[i]);
    if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[i]);
    if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[i]);
    if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[i]);
  }
  return out;
}

void requireTriangles(const Object& object, const Scene& scene) {
  if (object.mesh.primitive != PrimitiveKind::Triangles)
    throw std::runtime_error(scene.file.string() + ": \"normals\": \"face\"/\"smooth\" needs a triangle mesh; " +
                             object.mesh_description + " is not one");
}

}  // namespace

Mat3 normalMatrixFor(const Mat4& modelview, const Ex02Table& ex) {
  // Orthogonal columns of one length s (a rotation times s), to well within
  // float rounding of a composed transform (~1e-7); a scale of 1.0001 along
  // one axis is already 100 times outside.
  const Mat3 m(modelview);
  const float s2 = (glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2])) / 3.0f;
  if (!(s2 > 0) || !std::isfinite(s2)) return ex.normalMatrix(modelview);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(glm::dot(m[i], m[j]) / s2 - (i == j ? 1.0f : 0.0f)) > 1e-5f) return ex.normalMatrix(modelview);
  // The inverse transpose of s R is R / s = m / s^2; a rotation is its own.
  return std::abs(s2 - 1.0f) <= 1e-5f ? m : m / s2;
}

Scene withStudentNormals(const Scene& scene, const Ex02Table& ex) {
  Scene out = scene;
  for (Object& object : out.objects) {
    switch (object.normals) {
      case NormalSource::Mesh: break;
      case NormalSource::Face: {
        requireTriangles(object, scene);
        object.mesh = unshared(object.mesh);
        Mesh& m = object.mesh;
        m.normals.assign(m.positions.size(), Vec3(0));
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
          const Vec3 n = ex.faceNormal(m.positions[t], m.positions[t + 1], m.positions[t + 2]);
          m.normals[t] = m.normals[t + 1] = m.normals[t + 2] = n;
        }
        break;
      }
      case NormalSource::Smooth: {
        requireTriangles(object, scene);
        auto normals = ex.smoothNormals(object.mesh);
        if (normals.size() != object.mesh.positions.size())
          throw StudentError("EX2.9 smoothNormals", "returned " + std::to_string(normals.size()) +
                                                        " normals for a mesh of " +
                                                        std::to_string(object.mesh.positions.size()) + " vertices");
        object.mesh.normals = std::move(normals);
        break;
      }
    }
  }
  return out;
}

std::vector<Light> eyeSpaceLights(const Scene& scene) {
  const Mat4 view = scene.camera.viewMatrix();
  std::vector<Light> lights = scene.lights;
  for (Light& light : lights) {
    light.position = view * light.position;
    light.spot_direction = Mat3(view) * light.spot_direction;
  }
  return lights;
}

}  // namespace shadelab::detail

// Framework internals: students need not read this.
#include "gbuffer.h"

#include "framebuffer.h"
#include "shadelab/gl_context.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdlib>
#include <new>

#include <sys/mman.h>
#include <string>

namespace shadelab::detail {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_weights;
uniform mat4 u_modelview;
uniform mat4 u_mvp;
uniform mat4 u_normal_matrix;
out vec3 v_eye;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_weights;
void main() {
  vec4 eye = u_modelview * vec4(a_position, 1.0);
  v_eye = eye.xyz / eye.w;
  v_normal = mat3(u_normal_matrix) * a_normal;
  v_uv = a_uv;
  v_weights = a_weights;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

// Ids are stored as floats: exact up to 2^24 objects/triangles.
const char* kFragmentShader = R"(#version 330 core
uniform float u_object;
in vec3 v_eye;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_weights;
layout(location = 0) out vec4 o_position_object;
layout(location = 1) out vec4 o_normal_triangle;
layout(location = 2) out vec4 o_weights;
layout(location = 3) out vec4 o_uv;
layout(location = 4) out vec4 o_uv_derivatives;
void main() {
  o_position_object = vec4(v_eye, u_object + 1.0);
  o_normal_triangle = vec4(v_normal, float(gl_PrimitiveID));
  o_weights = vec4(v_weights, 0.0);
  o_uv = vec4(v_uv, gl_FrontFacing ? 1.0 : 0.0, 0.0);
  o_uv_derivatives = vec4(dFdx(v_uv), dFdy(v_uv));
}
)";

GLuint compile(const GlApi& gl, GLenum kind, const char* source) {
  GLuint shader = gl.glCreateShader(kind);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = 0;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw GlError(std::string("G-buffer shader does not compile: ") + log);
  }
  return shader;
}

class Program {
 public:
  explicit Program(const GlApi& gl) : gl_(gl) {
    GLuint vs = compile(gl, GL_VERTEX_SHADER, kVertexShader);
    GLuint fs = compile(gl, GL_FRAGMENT_SHADER, kFragmentShader);
    id_ = gl.glCreateProgram();
    gl.glAttachShader(id_, vs);
    gl.glAttachShader(id_, fs);
    gl.glLinkProgram(id_);
    gl.glDeleteShader(vs);
    gl.glDeleteShader(fs);
    GLint ok = 0;
    gl.glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.glGetProgramInfoLog(id_, sizeof log, nullptr, log);
      throw GlError(std::string("G-buffer program does not link: ") + log);
    }
  }
  ~Program() { gl_.glDeleteProgram(id_); }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  GLuint id() const { return id_; }

 private:
  const GlApi& gl_;
  GLuint id_ = 0;
};

// Non-indexed vertex stream of one object: 3 vertices per triangle, each with
// its own barycentric corner, so weights interpolate per triangle.
std::vector<float> expand(const Mesh& mesh, const std::vector<GTriangle>& triangles) {
  constexpr int kFloats = 11;
  std::vector<float> data;
  data.reserve(triangles.size() * 3 * kFloats);
  for (const GTriangle& t : triangles)
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t v = t.vertices[corner];
      const Vec3 p = mesh.positions[v];
      const Vec3 n = mesh.normals.empty() ? Vec3(0, 0, 1) : mesh.normals[v];
      const Vec2 uv = mesh.texcoords.empty() ? Vec2(0) : mesh.texcoords[v];
      const float w[3] = {corner == 0 ? 1.f : 0.f, corner == 1 ? 1.f : 0.f, corner == 2 ? 1.f : 0.f};
      data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, w[0], w[1], w[2]});
    }
  return data;
}

}  // namespace

std::vector<GTriangle> triangulate(const Mesh& mesh) {
  std::vector<GTriangle> triangles;
  const auto& ix = mesh.indices;
  switch (mesh.primitive) {
    case PrimitiveKind::Triangles:
      for (std::uint32_t p = 0; 3 * p + 2 < ix.size(); ++p)
        triangles.push_back({p, {ix[3 * p], ix[3 * p + 1], ix[3 * p + 2]}});
      break;
    case PrimitiveKind::Quads:
      for (std::uint32_t p = 0; 4 * p + 3 < ix.size(); ++p) {
        const std::uint32_t* q = &ix[4 * p];
        triangles.push_back({p, {q[0], q[1], q[2]}});
        triangles.push_back({p, {q[0], q[2], q[3]}});
      }
      break;
    case PrimitiveKind::Polygon:
      for (std::uint32_t i = 1; i + 1 < ix.size(); ++i) triangles.push_back({0, {ix[0], ix[i], ix[i + 1]}});
      break;
  }
  return triangles;
}

GBufferSample GBuffer::sample(int x, int y) const {
  GBufferSample s;
  const std::size_t at = (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
  const float* po = &targets[kPositionObject][at];
  if (po[3] < 0.5f) return s;
  s.object = static_cast<int>(std::lround(po[3])) - 1;
  s.eye_position = {po[0], po[1], po[2]};
  if (const auto& t = targets[kNormalTriangle]) {
    s.triangle = static_cast<int>(std::lround(t[at + 3]));
    s.eye_normal = {t[at], t[at + 1], t[at + 2]};
  }
  if (const auto& t = targets[kWeights]) s.weights = {t[at], t[at + 1], t[at + 2]};
  if (const auto& t = targets[kUvFacing]) {
    s.uv = {t[at], t[at + 1]};
    s.front_facing = t[at + 2] > 0.5f;
  }
  if (const auto& t = targets[kUvDerivatives]) {
    s.duv_dx = {t[at], t[at + 1]};
    s.duv_dy = {t[at + 2], t[at + 3]};
  }
  return s;
}

void HugePageBuffer::Free::operator()(float* p) const { std::free(p); }

std::unique_ptr<float[], HugePageBuffer::Free> HugePageBuffer::allocate(std::size_t floats) {
  constexpr std::size_t kHugePage = 2u << 20;
  const std::size_t bytes = (floats * sizeof(float) + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without THP it is plain memory
  return std::unique_ptr<float[], Free>(static_cast<float*>(p));
}

std::array<bool, kTargetCount> targetsNeeded(const Scene& scene) {
  bool textured = false;
  for (const Object& o : scene.objects) textured = textured || o.texture.has_value();
  return {true, true, !scene.lighting || usesColorMaterial(scene), scene.lighting || textured, textured};
}

GBuffer rasterizeGBuffer(const GlApi& gl, const Scene& scene, const std::function<Mat3(std::size_t)>& normal_matrix) {
  GBuffer g;
  g.width = scene.width;
  g.height = scene.height;
  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA32F, kTargetCount);
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LEQUAL);  // the same test the gl pipeline uses

  Program program(gl);
  gl.glUseProgram(program.id());
  GLuint vao = 0, vbo = 0;
  gl.glGenVertexArrays(1, &vao);
  gl.glBindVertexArray(vao);
  gl.glGenBuffers(1, &vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const GLsizei stride = 11 * sizeof(float);
  const int sizes[4] = {3, 3, 2, 3};
  for (int a = 0, offset = 0; a < 4; offset += sizes[a], ++a) {
    gl.glEnableVertexAttribArray(a);
    gl.glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset * sizeof(float))));
  }

  const Mat4 projection = scene.camera.projectionMatrix();
  const Mat4 view = scene.camera.viewMatrix();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    g.triangles.push_back(triangulate(object.mesh));
    const std::vector<float> data = expand(object.mesh, g.triangles.back());
    const Mat4 modelview = view * object.transform.matrix();
    const Mat4 mvp = projection * modelview;  // one product, as fixed-function GL forms it
    const Mat4 normals = Mat4(normal_matrix(i));
    gl.glUniformMatrix4fv(gl.glGetUniformLocation(program.id(), "u_modelview"), 1, GL_FALSE, glm::value_ptr(modelview));
    gl.glUniformMatrix4fv(gl.glGetUniformLocation(program.id(), "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    gl.glUniformMatrix4fv(gl.glGetUniformLocation(program.id(), "u_normal_matrix"), 1, GL_FALSE,
                          glm::value_ptr(normals));
    gl.glUniform1f(gl.glGetUniformLocation(program.id(), "u_object"), static_cast<float>(i));
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(data.size() / 11));
  }
  checkGl(gl, "rasterizing the G-buffer");
  gl.glBindVertexArray(0);
  gl.glDeleteBuffers(1, &vbo);
  gl.glDeleteVertexArrays(1, &vao);
  gl.glUseProgram(0);

  const auto needed = targetsNeeded(scene);
  const std::size_t floats = static_cast<std::size_t>(scene.width) * scene.height * 4;
  for (int t = 0; t < kTargetCount; ++t) {
    if (!needed[t]) continue;
    g.targets[t] = HugePageBuffer::allocate(floats);  // uninitialized: glReadPixels writes it all
    fb.readFloats(t, g.targets[t].get());
  }
  return g;
}

}  // namespace shadelab::detail

// Render time per pipeline on the same scenes (solutions), and the phong
// pipeline's per-pixel rate against a GLSL fragment shader computing the same
// Blinn-Phong equation on llvmpipe. Times are drawing + shading + read-back,
// without context creation (RenderResult::milliseconds), reported as manual time.
#include "shadelab/implementation.h"
#include "shadelab/meshes.h"
#include "shadelab/render.h"

#include <benchmark/benchmark.h>

#include <glm/gtc/type_ptr.hpp>

#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;
using namespace shadelab;

namespace {

const Implementation& solutions() {
  static auto impl = Implementation::load(fs::path(SHADELAB_BUILD_DIR) / "modules/shadelab_solutions.so");
  return *impl;
}

Scene sceneAt(const std::string& id, Pipeline pipeline, int size) {
  Scene s = loadScene(fs::path(SHADELAB_SOURCE_ROOT) / "exercises" / (id + ".json"));
  s.pipeline = pipeline;
  s.width = s.height = size;
  s.camera.aspect = 1;
  return s;
}

void renderPipeline(benchmark::State& state, const std::string& id, Pipeline pipeline) {
  const Scene scene = sceneAt(id, pipeline, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const RenderResult r = renderScene(scene, solutions());
    state.SetIterationTime(r.milliseconds / 1000.0);
  }
  state.counters["pixels"] = double(scene.width) * scene.height;
}

// The lecture's lit sphere; the same scene through each pipeline.
#define SHADELAB_PIPELINE_BENCH(scene_id, label)                                                              \
  BENCHMARK_CAPTURE(renderPipeline, label##_gl, scene_id, Pipeline::Gl)->Arg(256)->Arg(512)->UseManualTime();   \
  BENCHMARK_CAPTURE(renderPipeline, label##_gouraud, scene_id, Pipeline::Gouraud)                              \
      ->Arg(256)->Arg(512)->UseManualTime();                                                                   \
  BENCHMARK_CAPTURE(renderPipeline, label##_phong, scene_id, Pipeline::Phong)->Arg(256)->Arg(512)->UseManualTime();

SHADELAB_PIPELINE_BENCH("02_lighting/scenes/lecture_example_gouraud", lecture_sphere)
SHADELAB_PIPELINE_BENCH("02_lighting/scenes/three_lights_gouraud", three_lights)
SHADELAB_PIPELINE_BENCH("02_lighting/scenes/spot_gouraud", spot_plane)

// The same per-pixel Blinn-Phong as one GLSL fragment shader (one point light,
// non-local viewer), drawing the lecture's sphere into a 512x512 float target.
const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp, u_modelview;
out vec3 v_eye, v_normal;
void main() {
  v_eye = (u_modelview * vec4(a_position, 1)).xyz;
  v_normal = mat3(u_modelview) * a_position;  // unit sphere: the normal is the position
  gl_Position = u_mvp * vec4(a_position, 1);
})";
const char* kFragment = R"(#version 330 core
in vec3 v_eye, v_normal;
uniform vec3 u_light;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal), l = normalize(u_light - v_eye), h = normalize(l + vec3(0, 0, 1));
  float nl = dot(n, l);
  float spec = nl > 0.0 ? pow(max(dot(n, h), 0.0), 100.0) : 0.0;
  vec3 c = vec3(0, 0.8, 0.2) + vec3(0.04) + vec3(0.02) + max(nl, 0.0) * vec3(1, 0.8, 0) + spec * vec3(1);
  o_color = vec4(clamp(c, 0.0, 1.0), 1);
})";

void glslBlinnPhong(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  auto context = createHeadlessContext();
  const GlApi& gl = context->gl();
  GLuint fbo, color, depth;
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glGenRenderbuffers(1, &color);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, color);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, size, size);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  gl.glGenRenderbuffers(1, &depth);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, depth);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size, size);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  gl.glViewport(0, 0, size, size);
  auto compile = [&](GLenum kind, const char* source) {
    GLuint s = gl.glCreateShader(kind);
    gl.glShaderSource(s, 1, &source, nullptr);
    gl.glCompileShader(s);
    return s;
  };
  GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
  gl.glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragment));
  gl.glLinkProgram(program);
  gl.glUseProgram(program);
  const Mesh sphere = meshes::uvSphere(64, 128);
  std::vector<float> data;
  for (auto i : sphere.indices) data.insert(data.end(), {sphere.positions[i].x, sphere.positions[i].y, sphere.positions[i].z});
  GLuint vao, vbo;
  gl.glGenVertexArrays(1, &vao);
  gl.glBindVertexArray(vao);
  gl.glGenBuffers(1, &vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  gl.glEnableVertexAttribArray(0);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  const Scene scene = sceneAt("02_lighting/scenes/lecture_example_gouraud", Pipeline::Phong, size);
  const Mat4 modelview = scene.camera.viewMatrix(), mvp = scene.camera.projectionMatrix() * modelview;
  gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "u_modelview"), 1, GL_FALSE, glm::value_ptr(modelview));
  gl.glEnable(GL_DEPTH_TEST);
  std::vector<float> pixels(std::size_t(size) * size * 4);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glDrawArrays(GL_TRIANGLES, 0, GLsizei(data.size() / 3));
    gl.glReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, pixels.data());  // as the phong pipeline reads back
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["pixels"] = double(size) * size;
}
BENCHMARK(glslBlinnPhong)->Arg(256)->Arg(512)->UseManualTime();

}  // namespace

BENCHMARK_MAIN();

// Framework internals: students need not read this.
#include "fog_apply.h"
#include "gbuffer.h"
#include "lighting_setup.h"
#include "texture_setup.h"
#include "pipelines.h"
#include "point_line_raster.h"
#include "shadelab/student_error.h"
#include "shadelab/texture_images.h"

#include <algorithm>
#include <optional>
#include <exception>
#include <thread>

namespace shadelab::detail {

namespace {

// Unlit scenes (exercise 01): the color of the pixel from the vertex colors,
// flat (the provoking vertex's) or smooth (interpolated).
Color4 unlitColor(const Ex01Table& ex, const Scene& scene, const Object& object,
                  const GTriangle& triangle, const Vec3& weights) {
  const Mesh& mesh = object.mesh;
  if (scene.shade_model == ex01::ShadeModel::Flat) {
    const int n = static_cast<int>(mesh.verticesPerPrimitive());
    const int k = ex.provokingVertex(mesh.primitive, n);
    if (k < 0 || k >= n)
      throw StudentError("EX1.7 provokingVertex", "returned " + std::to_string(k) + " for a primitive of " +
                                                      std::to_string(n) + " vertices; expected 0.." +
                                                      std::to_string(n - 1));
    const std::size_t first = mesh.primitive == PrimitiveKind::Polygon ? 0 : std::size_t(triangle.primitive) * n;
    return mesh.colors[mesh.indices[first + k]];
  }
  const auto& v = triangle.vertices;
  return ex.interpolateSmooth(mesh.colors[v[0]], mesh.colors[v[1]], mesh.colors[v[2]], weights);
}

template <typename ShadeRow>
void forEachRowInParallel(int height, const ShadeRow& shade_row) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        for (int y = t; y < height; y += threads) shade_row(y);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (auto& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace

namespace {

// Texture coordinates GL would generate per vertex (texgen), from the
// student's math track: a sphere map's (s, t) replace the mesh's, so the
// G-buffer interpolates them (and their derivatives, for the level of detail)
// as GL does; a reflection map's eye-space vectors are kept per vertex and
// interpolated with the pixel's weights.
struct GeneratedTexcoords {
  std::vector<std::vector<Vec3>> reflections;  // per object, per vertex (empty unless a reflection map)
  Mat3 eye_to_world{1.0f};                     // what the gl pipeline's texture matrix does
};

GeneratedTexcoords generateTexcoords(Scene& scene, const Mat4& view, const Ex03Table& ex) {
  GeneratedTexcoords out;
  out.eye_to_world = glm::transpose(Mat3(view));
  for (Object& object : scene.objects) {
    out.reflections.emplace_back();
    if (texGen(object) == TexGenMode::None) continue;
    const Mat4 modelview = view * object.transform.matrix();
    const Mat3 normal_matrix = glm::transpose(glm::inverse(Mat3(modelview)));
    Mesh& mesh = object.mesh;
    if (texGen(object) == TexGenMode::SphereMap) mesh.texcoords.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const Vec4 eye = modelview * Vec4(mesh.positions[v], 1);
      const Vec3 position = Vec3(eye) / eye.w, normal = glm::normalize(normal_matrix * mesh.normals[v]);
      if (texGen(object) == TexGenMode::SphereMap)
        mesh.texcoords[v] = ex.sphereMapCoords(position, normal);
      else
        out.reflections.back().push_back(ex.reflectionVector(position, normal));
    }
  }
  return out;
}

// What the G-buffer sample of one object's pixel becomes: lit by shade() or
// colored as exercise 01 says, then textured by the student's sampler, then
// fogged by the student's fog functions.
struct PixelShader {
  const Scene& scene;
  const Implementation& impl;
  const GBuffer& g;
  const std::vector<Light>& lights;
  const std::vector<std::optional<PreparedTexture>>& textures;
  const std::vector<Mat4>& eye_to_object;
  bool color_material;
  const GeneratedTexcoords& generated;
  const std::array<Texture, 6>* faces;  // the background cube map, if the scene has one

  Color4 operator()(const GBufferSample& s) const {
    const Color4 color = unfogged(s);
    return scene.fog ? fogged(impl.ex04(), *scene.fog, s.eye_position, color) : color;
  }

  Color4 unfogged(const GBufferSample& s) const {
    const Object& object = scene.objects[s.object];
    if (texGen(object) == TexGenMode::ReflectionMap) return reflected(s);  // GL_REPLACE: the texel alone
    const auto& texture = textures[s.object];
    Color4 base;
    if (scene.lighting)
      base = impl.ex02().shade({s.eye_position, s.eye_normal, s.front_facing}, material(object, s), lights,
                               scene.light_model, scene.specular_model);
    else if (texture || object.draw == GlDraw::Framework)
      base = object.color;  // glColor, as the gl pipeline sets it
    else
      return unlitColor(impl.ex01(), scene, object, g.triangles[s.object][s.triangle], s.weights);
    if (!texture) return base;
    const Ex03Table& ex = impl.ex03();
    Vec2 st = s.uv;
    if (object.texcoords_from == TexcoordSource::LatLong)
      st = ex.latLongMapping(glm::normalize(Vec3(eye_to_object[s.object] * Vec4(s.eye_position, 1))));
    const Texture& level0 = texture->levels.front();
    const float lambda = ex.levelOfDetail(s.duv_dx, s.duv_dy, level0.width, level0.height);
    const Color4 texel = ex.sampleTexture(texture->levels, texture->sampler, st, lambda);
    return ex.textureEnvironment(texture->env, glm::clamp(base, Color4(0), Color4(1)), texel);
  }

  // The material a lit pixel is shaded with: with colour material, the one the
  // student's colorMaterial makes of the vertex colors interpolated to the pixel.
  Material material(const Object& object, const GBufferSample& s) const {
    if (!color_material) return object.material;
    const auto& v = g.triangles[s.object][s.triangle].vertices;
    const auto& c = object.mesh.colors;
    const Color4 color = s.weights[0] * c[v[0]] + s.weights[1] * c[v[1]] + s.weights[2] * c[v[2]];
    return impl.ex02().colorMaterial(object.material, color, colorMaterialOf(object));
  }

  // A background pixel: the cube map seen along the pixel's view ray, or the clear color.
  Color4 background(int x, int y) const {
    if (faces == nullptr) return scene.background;
    const float x_ndc = 2.0f * (x + 0.5f) / scene.width - 1.0f, y_ndc = 1.0f - 2.0f * (y + 0.5f) / scene.height;
    return cubeTexel(backgroundDirection(scene.camera, x_ndc, y_ndc));
  }

  // A reflection-mapped pixel: the vertices' reflection vectors interpolated as
  // GL interpolates (s, t, r), turned into the world by the texture matrix.
  Color4 reflected(const GBufferSample& s) const {
    const auto& v = g.triangles[s.object][s.triangle].vertices;
    const auto& r = generated.reflections[s.object];
    return cubeTexel(generated.eye_to_world * (s.weights[0] * r[v[0]] + s.weights[1] * r[v[1]] + s.weights[2] * r[v[2]]));
  }

  // The cube map's texel along a world direction, as GL_LINEAR with GL_CLAMP_TO_EDGE samples it.
  Color4 cubeTexel(const Vec3& direction) const {
    Vec2 st;
    const int face = static_cast<int>(impl.ex03().cubeMapFace(direction, st));
    if (face < 0 || face > 5)
      throw StudentError("EX3.11 cubeMapFace", "returned face " + std::to_string(face) +
                                                   ", which is no CubeFace; expected 0..5 (PositiveX..NegativeZ)");
    return impl.ex03().sampleBilinear((*faces)[face], st, WrapMode::ClampToEdge,
                                      WrapMode::ClampToEdge, Color4(0));
  }
};

}  // namespace

Image renderPhongPipeline(const GlApi& gl, const Scene& original, const Implementation& impl) {
  if (usesPointsOrLines(original)) return rasterizePointsAndLines(original, impl.ex01());  // no triangles to shade
  Scene scene = original.lighting ? withStudentNormals(original, impl.ex02()) : original;
  const Mat4 view = scene.camera.viewMatrix();
  const GeneratedTexcoords generated = generateTexcoords(scene, view, impl.ex03());
  const GBuffer g = rasterizeGBuffer(gl, scene, [&](std::size_t i) {
    const Mat4 modelview = view * scene.objects[i].transform.matrix();
    return scene.lighting ? normalMatrixFor(modelview, impl.ex02()) : glm::transpose(glm::inverse(Mat3(modelview)));
  });
  const std::vector<Light> lights = eyeSpaceLights(scene);
  std::vector<std::optional<PreparedTexture>> textures;
  std::vector<Mat4> eye_to_object;
  for (const Object& o : scene.objects) {
    textures.push_back(o.texture ? std::optional(prepareTexture(*o.texture, impl.ex03())) : std::nullopt);
    eye_to_object.push_back(glm::inverse(view * o.transform.matrix()));
  }
  std::optional<std::array<Texture, 6>> faces;
  if (scene.background_cube_map) {
    faces.emplace();
    for (int f = 0; f < 6; ++f) (*faces)[f] = textures::toFloat((*scene.background_cube_map)[f]);
  }
  const PixelShader shader{scene,     impl,      g, lights, textures, eye_to_object, usesColorMaterial(scene),
                           generated, faces ? &*faces : nullptr};
  Image image(scene.width, scene.height, scene.background);
  forEachRowInParallel(scene.height, [&](int y) {
    for (int x = 0; x < scene.width; ++x) {
      const GBufferSample s = g.sample(x, y);
      image.set(x, y, s.object < 0 ? shader.background(x, y) : shader(s));
    }
  });
  return image;
}

}  // namespace shadelab::detail

// Framework internals: students need not read this.
#include "framebuffer.h"
#include "lighting_setup.h"
#include "mesh_submit.h"
#include "pipelines.h"
#include "texture_setup.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::detail {

namespace {
void drawObject(const GlApi& gl, const Ex01Table& ex, const Object& object) {
  switch (object.draw) {
    case GlDraw::Parallelogram: {
      const float rgb[3] = {object.color.r, object.color.g, object.color.b};
      ex.drawParallelogram(rgb);
      break;
    }
    case GlDraw::ColoredMesh3f: ex.drawColoredMesh3f(object.mesh); break;
    case GlDraw::ColoredMesh3ub: ex.drawColoredMesh3ub(object.mesh); break;
    case GlDraw::Framework: submitMesh(gl, object.mesh); break;  // in the glColor just set
  }
}
GLint glFilter(Filter f, MipFilter mip) {
  if (mip == MipFilter::None) return f == Filter::Linear ? GL_LINEAR : GL_NEAREST;
  if (mip == MipFilter::Nearest) return f == Filter::Linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
  return f == Filter::Linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
}
GLint glWrap(WrapMode w) {
  switch (w) {
    case WrapMode::Repeat: return GL_REPEAT;
    case WrapMode::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case WrapMode::MirroredRepeat: return GL_MIRRORED_REPEAT;
    case WrapMode::ClampToBorder: return GL_CLAMP_TO_BORDER;
  }
  return GL_REPEAT;
}

// A texture with "upload": the framework creates it and sets its sampler
// state, the student's uploadPixels (EX3.18) hands GL the client rows, and the
// framework draws, so the scene grades EX3.18 alone.
void drawUploaded(const GlApi& gl, const Object& object, const Ex03Table& ex) {
  const TextureSpec& spec = *object.texture;
  GLuint name = 0;
  gl.glGenTextures(1, &name);
  gl.glBindTexture(GL_TEXTURE_2D, name);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // one level: mipmap filters read level 0
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(spec.sampler.mag, MipFilter::None));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(spec.sampler.min, spec.sampler.mip));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(spec.sampler.wrap_s));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(spec.sampler.wrap_t));
  gl.glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &spec.sampler.border[0]);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // GL's default, whatever an earlier upload set
  ex.uploadPixels(packRows(spec.image, *spec.upload));
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // and back, so no later upload depends on this one's
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
               spec.env == EnvMode::Modulate ? GL_MODULATE : spec.env == EnvMode::Replace ? GL_REPLACE : GL_DECAL);
  submitMesh(gl, object.mesh, {.texcoords = true, .normals = true});
  gl.glDisable(GL_TEXTURE_2D);
}

// A textured object: the student's GL track creates the texture (levels built
// by the student's math track), sets the environment and draws with glTexCoord.
void drawTextured(const GlApi& gl, const Object& object, const Ex03Table& ex) {
  if (object.texture->upload) return drawUploaded(gl, object, ex);
  const PreparedTexture texture = prepareTexture(*object.texture, ex);
  ex.createTexture(texture.levels8, texture.sampler);
  ex.setTextureEnvironment(texture.env);
  ex.drawTexturedMesh(object.mesh);
  gl.glDisable(GL_TEXTURE_2D);
}

// Lit scenes: the student's GL track sets the lighting state (lights with the
// view on the modelview stack, so GL moves them into eye space) and draws.
void drawLit(const GlApi& gl, const Scene& scene, const Implementation& impl, const Mat4& view) {
  const Ex02Table& ex = impl.ex02();
  ex.enableLighting(static_cast<int>(scene.lights.size()));
  ex.setLightModel(scene.light_model);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadMatrixf(glm::value_ptr(view));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) ex.setLight(static_cast<int>(i), scene.lights[i]);
  const bool color_material = usesColorMaterial(scene);
  for (const Object& object : scene.objects) {
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
    // Each object's mode, None included: left on from the object before, colour
    // material would light this one with its glColor instead of its material.
    if (color_material) ex.setColorMaterial(object.color_material.value_or(ColorMaterialMode::None));
    ex.setMaterial(object.material);
    if (object.texture)
      drawTextured(gl, object, impl.ex03());
    else if (color_material)
      submitMesh(gl, object.mesh, {.colors = &object.mesh.colors, .normals = true});  // drawLitMesh issues no glColor
    else
      ex.drawLitMesh(object.mesh);
  }
}

// The cube-map background: the student's cube map on a screen-filling quad at
// the far plane, each corner carrying its view ray as (s, t, r); GL interpolates
// them linearly, which is exact for rays through a plane.
void drawBackground(const GlApi& gl, const Scene& scene, const Ex03Table& ex) {
  ex.createCubeMap(*scene.background_cube_map);
  gl.glEnable(GL_TEXTURE_CUBE_MAP);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glBegin(GL_QUADS);
  for (const auto& [x, y] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
    const Vec3 d = backgroundDirection(scene.camera, x, y);
    gl.glTexCoord3f(d.x, d.y, d.z);
    const Vec3 corner(x, y, 1.0f);  // the far plane: every object drawn later is nearer
    gl.glVertex3fv(&corner[0]);
  }
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_CUBE_MAP);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix()));
  gl.glMatrixMode(GL_MODELVIEW);
}

}  // namespace

Image renderGlPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl,
                       std::vector<std::string>& gl_errors) {
  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA8, 1);
  beginFrame(gl, scene);
  // Smooth is GL's default; only a flat scene needs the student's glShadeModel.
  if (scene.shade_model == ex01::ShadeModel::Flat) impl.ex01().setShadeModel(ex01::ShadeModel::Flat);
  const Mat4 view = scene.camera.viewMatrix();
  if (scene.background_cube_map) drawBackground(gl, scene, impl.ex03());
  if (scene.fog) impl.ex04().setFog(*scene.fog);  // after the background: fog is for the objects
  if (scene.lighting) {
    drawLit(gl, withStudentNormals(scene, impl.ex02()), impl, view);
  } else {
    for (const Object& object : scene.objects) {
      gl.glMatrixMode(GL_MODELVIEW);
      gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
      gl.glColor4f(object.color.r, object.color.g, object.color.b, object.color.a);
      if (object.texture)
        drawTextured(gl, object, impl.ex03());
      else
        drawObject(gl, impl.ex01(), object);
    }
  }
  gl.glFinish();
  gl_errors = drainGlErrors(gl);
  return fb.read(0);
}

}  // namespace shadelab::detail

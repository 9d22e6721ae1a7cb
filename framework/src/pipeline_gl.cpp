// Framework internals: students need not read this.
#include "framebuffer.h"
#include "framework_lighting.h"
#include "lighting_setup.h"
#include "mesh_submit.h"
#include "pipelines.h"
#include "texture_setup.h"

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::detail {

namespace {
// Points and lines: the student's EX1.12 and EX1.13 draw them. A mesh's
// polygons as lines or points: the student's EX1.14 sets the mode, and the
// framework the size and draws, then fills again for the objects after it.
void drawPointsOrLines(const GlApi& gl, const Ex01Table& ex, const Object& object) {
  if (object.point_size) return ex.drawPoints(object.mesh, *object.point_size);
  if (object.lines) return ex.drawLines(object.mesh, *object.lines);
  gl.glPointSize(object.polygon_mode_size);
  gl.glLineWidth(object.polygon_mode_size);
  gl.glDisable(GL_LINE_STIPPLE);
  ex.setPolygonMode(object.polygon_mode);
  submitMesh(gl, object.mesh);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void drawObject(const GlApi& gl, const Ex01Table& ex, const Object& object) {
  if (drawsPointsOrLines(object)) return drawPointsOrLines(gl, ex, object);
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

// A 2D texture the framework creates and binds, with `sampler`'s state and
// room for `levels` levels, which the caller uploads.
void bindFrameworkTexture(const GlApi& gl, const SamplerState& sampler, int levels) {
  GLuint name = 0;
  gl.glGenTextures(1, &name);
  gl.glBindTexture(GL_TEXTURE_2D, name);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);  // mipmap filters read only these
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(sampler.mag, MipFilter::None));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(sampler.min, sampler.mip));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(sampler.wrap_s));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(sampler.wrap_t));
  gl.glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &sampler.border[0]);
}

GLint glEnv(EnvMode env) {
  return env == EnvMode::Modulate ? GL_MODULATE : env == EnvMode::Replace ? GL_REPLACE : GL_DECAL;
}

// A texture with "upload": the framework creates it and sets its sampler
// state, the student's uploadPixels (EX3.18) hands GL the client rows, and the
// framework draws, so the scene grades EX3.18 alone.
void drawUploaded(const GlApi& gl, const Object& object, const Ex03Table& ex) {
  const TextureSpec& spec = *object.texture;
  bindFrameworkTexture(gl, spec.sampler, 1);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // GL's default, whatever an earlier upload set
  ex.uploadPixels(packRows(spec.image, *spec.upload));
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // and back, so no later upload depends on this one's
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, glEnv(spec.env));
  submitMesh(gl, object.mesh, {.texcoords = true, .normals = true});
  gl.glDisable(GL_TEXTURE_2D);
}

// An object whose texture coordinates GL generates: the framework binds the
// texture (the object's sphere-map picture, or the background's cube map for
// a reflection map) and draws with normals only, and the student's setTexGen
// (EX3.21) makes the coordinates, so the scene grades EX3.21 (and EX3.15 for
// the cube map) alone. GL_NORMALIZE: GL generates from the transformed normal
// as it is, the math track from a unit one.
void drawGenerated(const GlApi& gl, const Object& object, const Ex03Table& ex, const Mat4& view, GLuint cube_map) {
  const bool reflection = texGen(object) == TexGenMode::ReflectionMap;
  const GLenum target = reflection ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
  if (reflection) {
    gl.glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map);
    // GL makes (s, t, r) in eye space, and the cube map holds the world's
    // directions: the texture matrix turns them back through the view's rotation.
    gl.glMatrixMode(GL_TEXTURE);
    gl.glLoadMatrixf(glm::value_ptr(Mat4(glm::transpose(Mat3(view)))));
    gl.glMatrixMode(GL_MODELVIEW);
  } else {
    const PreparedTexture texture = prepareTexture(*object.texture, ex);
    bindFrameworkTexture(gl, texture.sampler, static_cast<int>(texture.levels8.size()));
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t level = 0; level < texture.levels8.size(); ++level) {
      const Texture8& t = texture.levels8[level];
      gl.glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA8, t.width, t.height, 0, GL_RGBA,
                      GL_UNSIGNED_BYTE, t.rgba.data());
    }
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  }
  gl.glEnable(target);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, glEnv(reflection ? EnvMode::Replace : object.texture->env));
  gl.glEnable(GL_NORMALIZE);
  ex.setTexGen(texGen(object));
  submitMesh(gl, object.mesh, {.normals = true});
  ex.setTexGen(TexGenMode::None);  // the objects after this one take their coordinates from glTexCoord again
  gl.glDisable(GL_NORMALIZE);
  gl.glDisable(target);
  if (reflection) {
    gl.glMatrixMode(GL_TEXTURE);
    gl.glLoadIdentity();
    gl.glMatrixMode(GL_MODELVIEW);
  }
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
    if (color_material) ex.setColorMaterial(colorMaterialOf(object));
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
// Returns the cube map's name, for the objects that reflect it.
GLuint drawBackground(const GlApi& gl, const Scene& scene, const Ex03Table& ex) {
  const GLuint name = ex.createCubeMap(*scene.background_cube_map);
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
  return name;
}

}  // namespace

Image renderGlPipeline(const GlApi& gl, const Scene& scene, const Implementation& impl,
                       std::vector<std::string>& gl_errors) {
  Framebuffer fb(gl, scene.width, scene.height, GL_RGBA8, 1);
  beginFrame(gl, scene);
  // Smooth is GL's default; only a flat scene needs the student's glShadeModel.
  // A look scene (EX2.18 alone) sets it with the framework's own call.
  if (scene.shade_model == ex01::ShadeModel::Flat) {
    if (usesLooks(scene)) gl.glShadeModel(GL_FLAT);
    else impl.ex01().setShadeModel(ex01::ShadeModel::Flat);
  }
  const Mat4 view = scene.camera.viewMatrix();
  const GLuint cube_map = scene.background_cube_map ? drawBackground(gl, scene, impl.ex03()) : 0;
  if (scene.fog) impl.ex04().setFog(*scene.fog);  // after the background: fog is for the objects
  if (scene.lighting && usesLooks(scene)) {
    drawFrameworkLit(gl, scene, view);  // the materials practical: the framework lights it
  } else if (scene.lighting) {
    drawLit(gl, withStudentNormals(scene, impl.ex02()), impl, view);
  } else {
    for (const Object& object : scene.objects) {
      gl.glMatrixMode(GL_MODELVIEW);
      gl.glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
      gl.glColor4f(object.color.r, object.color.g, object.color.b, object.color.a);
      if (texGen(object) != TexGenMode::None)
        drawGenerated(gl, object, impl.ex03(), view, cube_map);
      else if (object.texture)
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

// Exercise 03 - Texture. Implement each function; the contracts are in
// framework/include/shadelab/api/ex03_texture.h and the task in README.md.
// Each stub throws NotImplemented until you replace it.
#include "shadelab/api/ex03_texture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>

namespace shadelab::ex03 {

int wrapIndex(long long i, int size, WrapMode mode) {
  // TODO(EX3.1): Repeat, ClampToEdge, MirroredRepeat, or -1 for the border.
  (void)i;
  (void)size;
  (void)mode;
  throw NotImplemented("EX3.1 wrapIndex");
}

Color4 sampleNearest(const Texture& texture, const Vec2& st, WrapMode wrap_s, WrapMode wrap_t,
                     const Color4& border) {
  // TODO(EX3.2): the texel at floor(s W), floor(t H), wrapped.
  (void)texture;
  (void)st;
  (void)wrap_s;
  (void)wrap_t;
  (void)border;
  throw NotImplemented("EX3.2 sampleNearest");
}

Color4 sampleBilinear(const Texture& texture, const Vec2& st, WrapMode wrap_s, WrapMode wrap_t,
                      const Color4& border) {
  // TODO(EX3.3): blend the four texels around (s W - 1/2, t H - 1/2).
  (void)texture;
  (void)st;
  (void)wrap_s;
  (void)wrap_t;
  (void)border;
  throw NotImplemented("EX3.3 sampleBilinear");
}

Texture halveTexture(const Texture& level) {
  // TODO(EX3.4): average each 2x2 block into the next level.
  (void)level;
  throw NotImplemented("EX3.4 halveTexture");
}

float levelOfDetail(const Vec2& dst_dx, const Vec2& dst_dy, int width, int height) {
  // TODO(EX3.5): log2 of the longer scaled derivative.
  (void)dst_dx;
  (void)dst_dy;
  (void)width;
  (void)height;
  throw NotImplemented("EX3.5 levelOfDetail");
}

Color4 sampleTexture(const std::vector<Texture>& levels, const SamplerState& sampler, const Vec2& st, float lambda) {
  // TODO(EX3.6): magnification or minification, then the mipmap rule.
  (void)levels;
  (void)sampler;
  (void)st;
  (void)lambda;
  throw NotImplemented("EX3.6 sampleTexture");
}

int nearestPowerOfTwo(int n) {
  // TODO(EX3.7): gluBuild2DMipmaps' rounding to a power of two.
  (void)n;
  throw NotImplemented("EX3.7 nearestPowerOfTwo");
}

Texture8 scaleImage(const Texture8& image, int out_width, int out_height) {
  // TODO(EX3.8): gluScaleImage, bit for bit (README.md).
  (void)image;
  (void)out_width;
  (void)out_height;
  throw NotImplemented("EX3.8 scaleImage");
}

Vec2 latLongMapping(const Vec3& p) {
  // TODO(EX3.9): s from the longitude, t from the latitude.
  (void)p;
  throw NotImplemented("EX3.9 latLongMapping");
}

Color4 textureEnvironment(EnvMode mode, const Color4& fragment, const Color4& texel) {
  // TODO(EX3.10): modulate, replace or decal.
  (void)mode;
  (void)fragment;
  (void)texel;
  throw NotImplemented("EX3.10 textureEnvironment");
}

CubeFace cubeMapFace(const Vec3& direction, Vec2& st) {
  // TODO(EX3.11): the major axis, then GL's (sc, tc, ma) table.
  (void)direction;
  (void)st;
  throw NotImplemented("EX3.11 cubeMapFace");
}

int unpackRowStride(int width, int components, int alignment) {
  // TODO(EX3.16): width * components bytes, rounded up to a multiple of alignment.
  (void)width;
  (void)components;
  (void)alignment;
  throw NotImplemented("EX3.16 unpackRowStride");
}

Texture8 unpackPixels(const PixelRows& pixels) {
  // TODO(EX3.17): each row starts unpackRowStride(...) bytes after the one before; RGB gets alpha 255.
  (void)pixels;
  throw NotImplemented("EX3.17 unpackPixels");
}

Vec3 reflectionVector(const Vec3& eye_position, const Vec3& eye_normal) {
  // TODO(EX3.19): u = eye_position normalized; r = u - 2 (n . u) n.
  (void)eye_position;
  (void)eye_normal;
  throw NotImplemented("EX3.19 reflectionVector");
}

Vec2 sphereMapCoords(const Vec3& eye_position, const Vec3& eye_normal) {
  // TODO(EX3.20): r from EX3.19, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (rx / m + 1/2, ry / m + 1/2).
  (void)eye_position;
  (void)eye_normal;
  throw NotImplemented("EX3.20 sphereMapCoords");
}

unsigned createTexture(const std::vector<Texture8>& levels, const SamplerState& sampler) {
  // TODO(EX3.12): glGenTextures, glBindTexture, glTexImage2D per level, glTexParameteri.
  (void)levels;
  (void)sampler;
  throw NotImplemented("EX3.12 createTexture");
}

void setTextureEnvironment(EnvMode mode) {
  // TODO(EX3.13): glEnable(GL_TEXTURE_2D), glTexEnvi.
  (void)mode;
  throw NotImplemented("EX3.13 setTextureEnvironment");
}

void drawTexturedMesh(const Mesh& mesh) {
  // TODO(EX3.14): glBegin; per index glTexCoord2f, glNormal3f, glVertex3f; glEnd.
  (void)mesh;
  throw NotImplemented("EX3.14 drawTexturedMesh");
}

unsigned createCubeMap(const std::array<Texture8, 6>& faces) {
  // TODO(EX3.15): GL_TEXTURE_CUBE_MAP, six glTexImage2D, linear, clamp to edge.
  (void)faces;
  throw NotImplemented("EX3.15 createCubeMap");
}

void uploadPixels(const PixelRows& pixels) {
  // TODO(EX3.18): glPixelStorei(GL_UNPACK_ALIGNMENT, ...), then glTexImage2D with GL_RGB or GL_RGBA.
  (void)pixels;
  throw NotImplemented("EX3.18 uploadPixels");
}

void setTexGen(TexGenMode mode) {
  // TODO(EX3.21): glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, ...) per coordinate, glEnable(GL_TEXTURE_GEN_S), ...
  (void)mode;
  throw NotImplemented("EX3.21 setTexGen");
}

}  // namespace shadelab::ex03

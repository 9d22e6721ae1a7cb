// Exercise 03 - Texture. The contract of every function you implement in
// exercises/03_texture/texture.cpp. Read exercises/03_texture/README.md first.
//
// Conventions (OpenGL 2.1, §3.8): a texture of W x H texels covers (s, t) in
// [0,1]^2; texel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H).
// Indices are integers; compute them with std::floor, never with a cast (a cast
// truncates toward zero: -0.25 must give -1, not 0).
#pragma once

#include "shadelab/api/mesh.h"
#include "shadelab/api/texture_types.h"

#include <array>
#include <vector>

namespace shadelab::ex03 {

// ---- Math track ---------------------------------------------------------------

// EX3.1  Wrap a texel index i (any integer) into [0, size) for `mode`, or return
//        -1 for "use the border color" (ClampToBorder outside [0, size)).
//        Repeat: i mod size (non-negative). ClampToEdge: clamp to [0, size-1].
//        MirroredRepeat: period 2*size, the second half mirrored:
//        m = i mod 2size; m < size ? m : 2size - 1 - m.
int wrapIndex(long long i, int size, WrapMode mode);

// EX3.2  GL_NEAREST: the texel containing (s, t): i = floor(s W), j = floor(t H),
//        each wrapped with EX3.1; the border color where it says -1.
//        A NaN or infinite coordinate counts as 0. Huge coordinates must not
//        overflow: do the floor in double and wrap in 64-bit integers.
Color4 sampleNearest(const Texture& texture, const Vec2& st, WrapMode wrap_s, WrapMode wrap_t,
                     const Color4& border);

// EX3.3  GL_LINEAR: u = s W - 1/2, i0 = floor(u), i1 = i0 + 1, a = u - i0 (same
//        for t: j0, j1, b); the four texels wrapped with EX3.1 (border where -1),
//        blended (1-a)(1-b) T00 + a(1-b) T10 + (1-a) b T01 + a b T11.
//        NaN/Inf coordinates count as 0, as in EX3.2.
Color4 sampleBilinear(const Texture& texture, const Vec2& st, WrapMode wrap_s, WrapMode wrap_t,
                      const Color4& border);

// EX3.4  The next mipmap level: max(1, W/2) x max(1, H/2) texels (integer
//        division), each the average of the 2x2 block (2i..2i+1, 2j..2j+1) of
//        the level above; where a side is already 1, average the 2 (or 1) texels
//        along the other side. A trailing odd row or column is dropped.
Texture halveTexture(const Texture& level);

// EX3.5  The level of detail lambda = log2(rho) from the screen-space
//        derivatives of (s, t): rho = max(|(ds/dx W, dt/dx H)|, |(ds/dy W, dt/dy H)|)
//        (Euclidean lengths). rho = 0 gives -infinity.
float levelOfDetail(const Vec2& dst_dx, const Vec2& dst_dy, int width, int height);

// EX3.6  A complete texture lookup, as GL 2.1 does it. levels[0] is the base
//        level, levels[k+1] = halveTexture(levels[k]) (possibly only levels[0]).
//        lambda <= 0: magnification, sampler.mag on level 0.
//        lambda > 0: minification with sampler.min and sampler.mip:
//          MipFilter::None:    sampler.min on level 0;
//          MipFilter::Nearest: level d = (lambda <= 0.5 ? 0 : ceil(lambda + 0.5) - 1),
//                              clamped to the last level;
//          MipFilter::Linear:  levels d = floor(lambda) and d + 1 (both clamped to the
//                              last level), blended by the fraction lambda - floor(lambda).
Color4 sampleTexture(const std::vector<Texture>& levels, const SamplerState& sampler, const Vec2& st, float lambda);

// EX3.7  gluBuild2DMipmaps' choice of a power of two for a size n >= 1: the
//        power of two below n, or the one above when n >= 1.5 times that power
//        (3 -> 4, 5 -> 4, 6 -> 8, 100 -> 128, 640 -> 512).
int nearestPowerOfTwo(int n);

// EX3.8  gluScaleImage(GL_RGBA, w, h, GL_UNSIGNED_BYTE, ..., out_w, out_h,
//        GL_UNSIGNED_BYTE, ...), bit for bit: see README.md for GLU's algorithm
//        (16-bit intermediate, exact 2x halving, area-weighted box filter with
//        wrap-around, truncation back to 8 bits).
Texture8 scaleImage(const Texture8& image, int out_width, int out_height);

// EX3.9  The latitude-longitude (equirectangular) mapping: texture coordinates
//        of a point p on the unit sphere, matching the framework's UV sphere
//        (poles on the z axis). Not GL_SPHERE_MAP, which is EX3.20:
//        s = atan2(y, x) / (2 pi), moved into [0, 1); t = 0.5 + asin(z) / pi.
Vec2 latLongMapping(const Vec3& p);

// EX3.10 The texture environment: the fragment color f (lit or glColor) and the
//        texel c combined as glTexEnv's mode does for an RGBA texture:
//        Modulate: (f.rgb c.rgb, f.a c.a); Replace: c;
//        Decal: (f.rgb (1 - c.a) + c.rgb c.a, f.a).
Color4 textureEnvironment(EnvMode mode, const Color4& fragment, const Color4& texel);

// EX3.11 Which cube-map face a direction d (not all zero) looks up, and where on
//        it, per GL's table: the major axis is the largest |component| (ties: x
//        before y before z); with sc, tc, ma from the table
//          +X: (-z, -y, x)  -X: (z, -y, x)  +Y: (x, z, y)  -Y: (x, -z, y)
//          +Z: (x, -y, z)   -Z: (-x, -y, z)
//        st = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2).
CubeFace cubeMapFace(const Vec3& direction, Vec2& st);

// EX3.16 The bytes from the start of one row of client pixels to the next, as
//        glTexImage2D's unpacking computes it for GL_UNSIGNED_BYTE: a row holds
//        width * components bytes, rounded up to a multiple of alignment
//        (width >= 1, components 1..4, alignment 1, 2, 4 or 8).
//        (5, 3, 4) -> 16; (4, 3, 4) -> 12; (5, 3, 1) -> 15; (1, 3, 8) -> 8.
int unpackRowStride(int width, int components, int alignment);

// EX3.17 The texels GL makes of `pixels`: texel (i, j), component c, is
//        bytes[j * unpackRowStride(width, components, alignment) + i * components + c];
//        an RGB pixel gets alpha 255 (GL completes a missing alpha with 1).
//        Returns width x height RGBA texels, row 0 first.
Texture8 unpackPixels(const PixelRows& pixels);

// EX3.19 GL_REFLECTION_MAP's texture coordinates (GL 2.1 §2.11.4): the eye-space
//        direction r = u - 2 (n . u) n in which the surface at eye-space position
//        p, with unit eye-space normal n, mirrors the eye (at the origin); u is p
//        normalized, or (0, 0, 0) where p is the eye itself.
Vec3 reflectionVector(const Vec3& eye_position, const Vec3& eye_normal);

// EX3.20 GL_SPHERE_MAP's (s, t) for the same vertex: with r from EX3.19 and
//        m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx / m + 1/2, t = ry / m + 1/2;
//        where m = 0 (r = (0, 0, -1): straight back at the eye) s = t = 1/2. The
//        sphere map is the picture of a mirror ball seen from far along -z:
//        every direction lands in the disk of radius 1/2 around (1/2, 1/2).
Vec2 sphereMapCoords(const Vec3& eye_position, const Vec3& eye_normal);

// ---- GL track -------------------------------------------------------------------

// EX3.12 Create a 2D texture from the mipmap levels (levels[0] = base; upload
//        every level with glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, ...,
//        GL_RGBA, GL_UNSIGNED_BYTE, ...) after glPixelStorei(GL_UNPACK_ALIGNMENT, 1)),
//        set the four filters/wrap parameters and the border color from `sampler`,
//        and return the texture name (from glGenTextures). It stays bound.
unsigned createTexture(const std::vector<Texture8>& levels, const SamplerState& sampler);

// EX3.13 glEnable(GL_TEXTURE_2D) and glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, ...).
void setTextureEnvironment(EnvMode mode);

// EX3.14 Draw the mesh: one glBegin/glEnd in the mode of mesh.primitive; per index
//        glTexCoord2f, glNormal3f (if the mesh has normals), glVertex3f.
void drawTexturedMesh(const Mesh& mesh);

// EX3.15 Create a cube map (GL_TEXTURE_CUBE_MAP) from six square faces in
//        CubeFace order, with GL_LINEAR filters and GL_CLAMP_TO_EDGE on s, t and r.
//        Return its name; it stays bound.
unsigned createCubeMap(const std::array<Texture8, 6>& faces);

// EX3.18 Upload `pixels` as level 0 of the bound GL_TEXTURE_2D (the framework
//        has created it and set its filters): glPixelStorei(GL_UNPACK_ALIGNMENT,
//        pixels.alignment), then glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width,
//        height, 0, GL_RGB (3 components) or GL_RGBA (4), GL_UNSIGNED_BYTE,
//        bytes). GL's default alignment is 4: without the call, rows written
//        with another alignment are read from the wrong place and the picture
//        shears.
void uploadPixels(const PixelRows& pixels);

// EX3.21 Texture coordinate generation (glTexGen) for `mode`:
//        SphereMap:     GL_TEXTURE_GEN_MODE GL_SPHERE_MAP for s and t, and enable
//                       GL_TEXTURE_GEN_S and GL_TEXTURE_GEN_T;
//        ReflectionMap: GL_REFLECTION_MAP for s, t and r, and enable the three;
//        None:          disable GL_TEXTURE_GEN_S, _T, _R and _Q.
//        Enabled, GL computes each vertex's texture coordinates itself and
//        ignores glTexCoord.
void setTexGen(TexGenMode mode);

}  // namespace shadelab::ex03

// ---- The list of this exercise's functions (framework use) ------------------
// X(tag, name, track), one line per function above, as in ex01_color.h: a
// new function is its contract above plus its line here.
#define SHADELAB_EX03_FUNCTIONS(X)       \
  X(EX3_1, wrapIndex, Math)              \
  X(EX3_2, sampleNearest, Math)          \
  X(EX3_3, sampleBilinear, Math)         \
  X(EX3_4, halveTexture, Math)           \
  X(EX3_5, levelOfDetail, Math)          \
  X(EX3_6, sampleTexture, Math)          \
  X(EX3_7, nearestPowerOfTwo, Math)      \
  X(EX3_8, scaleImage, Math)             \
  X(EX3_9, latLongMapping, Math)         \
  X(EX3_10, textureEnvironment, Math)    \
  X(EX3_11, cubeMapFace, Math)           \
  X(EX3_12, createTexture, Gl)           \
  X(EX3_13, setTextureEnvironment, Gl)   \
  X(EX3_14, drawTexturedMesh, Gl)        \
  X(EX3_15, createCubeMap, Gl)           \
  X(EX3_16, unpackRowStride, Math)       \
  X(EX3_17, unpackPixels, Math)          \
  X(EX3_18, uploadPixels, Gl)            \
  X(EX3_19, reflectionVector, Math)      \
  X(EX3_20, sphereMapCoords, Math)       \
  X(EX3_21, setTexGen, Gl)

// Exercise 03 - Texture: reference solution (instructors only).
#include "shadelab/api/ex03_texture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <string_view>
#include <cstdlib>

namespace shadelab::ex03 {

// Each solution file stands alone (it compiles when submitted as is): its
// helpers live here, not in a shared header.
namespace {

// The glBegin mode of a mesh's primitive kind.
GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

// Known student mistakes (docs/mistakes.md): solutions/CMakeLists.txt builds
// one module per name in solutions/mistakes.json with SHADELAB_MISTAKE="Name".
// In the normal build no name matches and every mistake("...") compiles away.
#ifndef SHADELAB_MISTAKE
#define SHADELAB_MISTAKE ""
#endif
constexpr bool mistake(std::string_view name) { return name == SHADELAB_MISTAKE; }

}  // namespace

namespace {
constexpr double kPi = 3.14159265358979323846;

// floor(u) as a 64-bit texel index; NaN/Inf count as 0. Beyond 2^62 only the
// index modulo 2 * size (repeat, mirror) and its sign (clamps) matter, so the
// result keeps both: sign * K + fmod(floor(u), 2 size), K a multiple of 2 size.
long long floorIndex(double u, int size) {
  if (!std::isfinite(u)) return 0;
  const double f = std::floor(u);
  if (std::fabs(f) < 0x1p62) return static_cast<long long>(f);
  const long long period = 2LL * size;
  const long long k = ((1LL << 62) / period) * period;
  return (f > 0 ? k : -k) + static_cast<long long>(std::fmod(f, static_cast<double>(period)));
}

double finiteOrZero(float v) { return std::isfinite(v) ? v : 0.0; }

Color4 fetch(const Texture& t, long long i, long long j, WrapMode ws, WrapMode wt, const Color4& border) {
  const int x = wrapIndex(i, t.width, ws), y = wrapIndex(j, t.height, wt);
  return x < 0 || y < 0 ? border : t.texel(x, y);
}

Color4 sampleWith(Filter filter, const Texture& t, const Vec2& st, const SamplerState& s) {
  return filter == Filter::Nearest ? sampleNearest(t, st, s.wrap_s, s.wrap_t, s.border)
                                   : sampleBilinear(t, st, s.wrap_s, s.wrap_t, s.border);
}

GLint glWrap(WrapMode m) {
  switch (m) {
    case WrapMode::Repeat: return GL_REPEAT;
    case WrapMode::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case WrapMode::MirroredRepeat: return GL_MIRRORED_REPEAT;
    case WrapMode::ClampToBorder: return GL_CLAMP_TO_BORDER;
  }
  return GL_REPEAT;
}

GLint glMinFilter(Filter min, MipFilter mip) {
  const bool linear = min == Filter::Linear;
  switch (mip) {
    case MipFilter::None: return linear ? GL_LINEAR : GL_NEAREST;
    case MipFilter::Nearest: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::Linear: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_NEAREST;
}

}  // namespace

int wrapIndex(long long i, int size, WrapMode mode) {
  const long long n = size;
  switch (mode) {
    case WrapMode::Repeat:
      // i % n keeps the sign of i in C++; abs() "fixes" it, mirroring -1 to 1 instead of n - 1
      if (mistake("RepeatWrongForNegative")) return static_cast<int>(std::llabs(i % n));
      return static_cast<int>(((i % n) + n) % n);
    case WrapMode::ClampToEdge: return static_cast<int>(std::clamp(i, 0LL, n - 1));
    case WrapMode::MirroredRepeat: {
      const long long m = ((i % (2 * n)) + 2 * n) % (2 * n);
      if (mistake("MirroredRepeatStartsMirrored")) return static_cast<int>(m < n ? n - 1 - m : m - n);  // [0, 1) flipped
      return static_cast<int>(m < n ? m : 2 * n - 1 - m);
    }
    case WrapMode::ClampToBorder: return i < 0 || i >= n ? -1 : static_cast<int>(i);
  }
  return 0;
}

Color4 sampleNearest(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  const double shift = mistake("NearestHalfTexelOff") ? 0.5 : 0.0;  // round(s W) instead of floor
  // A cast truncates toward zero: s W = -0.25 gives texel 0, not -1.
  const auto index = [&](double u) { return mistake("NearestIndexCast") ? std::trunc(u) : u; };
  return fetch(t, floorIndex(index(finiteOrZero(st.x) * t.width + shift), t.width),
               floorIndex(index(finiteOrZero(st.y) * t.height + shift), t.height), ws, wt, border);
}

Color4 sampleBilinear(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  const double half = mistake("BilinearNoHalfTexel") ? 0.0 : 0.5;
  const double u = finiteOrZero(st.x) * t.width - half, v = finiteOrZero(st.y) * t.height - half;
  const long long i0 = floorIndex(u, t.width), j0 = floorIndex(v, t.height);
  float a = static_cast<float>(u - std::floor(u)), b = static_cast<float>(v - std::floor(v));
  if (mistake("BilinearWeightsSwapped")) a = 1 - a, b = 1 - b;  // the far texel weighted as the near one
  const Color4 t00 = fetch(t, i0, j0, ws, wt, border), t10 = fetch(t, i0 + 1, j0, ws, wt, border);
  const Color4 t01 = fetch(t, i0, j0 + 1, ws, wt, border), t11 = fetch(t, i0 + 1, j0 + 1, ws, wt, border);
  return (1 - a) * (1 - b) * t00 + a * (1 - b) * t10 + (1 - a) * b * t01 + a * b * t11;
}

Texture halveTexture(const Texture& level) {
  Texture out;
  out.width = std::max(1, level.width / 2);
  out.height = std::max(1, level.height / 2);
  out.texels.resize(static_cast<std::size_t>(out.width) * out.height);
  const int dx = level.width > 1 ? 1 : 0, dy = level.height > 1 ? 1 : 0;
  const float count = static_cast<float>((dx + 1) * (dy + 1));
  for (int j = 0; j < out.height; ++j)
    for (int i = 0; i < out.width; ++i) {
      const int x = (dx + 1) * i, y = (dy + 1) * j;
      Color4 sum = level.texel(x, y);
      if (dx) sum += level.texel(x + 1, y);
      if (dy) sum += level.texel(x, y + 1);
      if (dx && dy) sum += level.texel(x + 1, y + 1);
      out.texels[static_cast<std::size_t>(j) * out.width + i] =
          mistake("HalveTextureTakesOneTexel") ? level.texel(x, y) : sum / count;
    }
  return out;
}

float levelOfDetail(const Vec2& dx, const Vec2& dy, int width, int height) {
  const float rx = std::hypot(dx.x * width, dx.y * height), ry = std::hypot(dy.x * width, dy.y * height);
  if (mistake("LevelOfDetailWithoutLog2")) return std::max(rx, ry);
  return std::log2(mistake("LevelOfDetailMinInsteadOfMax") ? std::min(rx, ry) : std::max(rx, ry));
}

Color4 sampleTexture(const std::vector<Texture>& levels, const SamplerState& s, const Vec2& given,
                     float lambda) {
  // t flipped "because images start at the top"; but row 0 of a GL texture is already t = 0
  const Vec2 st = mistake("FlippedV") ? Vec2(given.x, 1.0f - given.y) : given;
  if (!(lambda > 0.0f)) return sampleWith(s.mag, levels[0], st, s);
  const int last = static_cast<int>(levels.size()) - 1;
  switch (s.mip) {
    case MipFilter::None: return sampleWith(s.min, levels[0], st, s);
    case MipFilter::Nearest: {
      const int d = lambda <= 0.5f ? 0 : static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
      return sampleWith(s.min, levels[std::min(d, last)], st, s);
    }
    case MipFilter::Linear: {
      const float whole = std::floor(lambda);
      const int d = static_cast<int>(std::min<float>(whole, static_cast<float>(last)));
      if (d >= last) return sampleWith(s.min, levels[last], st, s);
      const float f = lambda - whole;
      return (1 - f) * sampleWith(s.min, levels[d], st, s) + f * sampleWith(s.min, levels[d + 1], st, s);
    }
  }
  return sampleWith(s.min, levels[0], st, s);
}

int nearestPowerOfTwo(int n) {
  long long power = 1;  // 64-bit: 2 * power and 3 * power must not overflow for n near 2^31
  if (mistake("NearestPowerOfTwoAlwaysUp")) {  // the next power of two, never the one below
    while (power < n) power *= 2;
    return static_cast<int>(power);
  }
  while (power * 2 <= n) power *= 2;
  if (mistake("NearestPowerOfTwoAlwaysDown")) return static_cast<int>(power);  // the power below, never the next
  return static_cast<int>(2LL * n >= 3 * power ? power * 2 : power);
}

Texture8 scaleImage(const Texture8& in, int out_w, int out_h) {
  constexpr int kComponents = 4;
  const int in_w = in.width, in_h = in.height;
  std::vector<unsigned short> data(in.rgba.size());  // GLU works in 16 bits: b * 257
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<unsigned short>(in.rgba[k] * 257);
  std::vector<unsigned short> out(static_cast<std::size_t>(out_w) * out_h * kComponents);

  if (in_w == 2 * out_w && in_h == 2 * out_h) {  // GLU's halveImage: rounded integer mean
    for (int i = 0; i < out_h; ++i)
      for (int j = 0; j < out_w; ++j)
        for (int k = 0; k < kComponents; ++k) {
          auto at = [&](int y, int x) { return int(data[(std::size_t(y) * in_w + x) * kComponents + k]); };
          out[(std::size_t(i) * out_w + j) * kComponents + k] = static_cast<unsigned short>(
              (at(2 * i, 2 * j) + at(2 * i, 2 * j + 1) + at(2 * i + 1, 2 * j) + at(2 * i + 1, 2 * j + 1) + 2) / 4);
        }
  } else {  // GLU's scale_internal: an area-weighted box, in float, indices wrapping
    const float conv_x = float(in_w) / float(out_w), conv_y = float(in_h) / float(out_h);
    const float half_x = conv_x / 2, half_y = conv_y / 2;
    for (int i = 0; i < out_h; ++i) {
      const float cy = conv_y * (float(i) + 0.5f);
      const float low_y = in_h > out_h ? cy - half_y : cy - 0.5f;
      const float high_y = in_h > out_h ? cy + half_y : cy + 0.5f;
      for (int j = 0; j < out_w; ++j) {
        const float cx = conv_x * (float(j) + 0.5f);
        const float low_x = in_w > out_w ? cx - half_x : cx - 0.5f;
        const float high_x = in_w > out_w ? cx + half_x : cx + 0.5f;
        float totals[kComponents] = {0, 0, 0, 0};
        float area = 0;
        float y = low_y;
        int y_int = int(std::floor(y));
        while (y < high_y) {
          const int y_index = (y_int + in_h) % in_h;
          const float y_percent = high_y < float(y_int + 1) ? high_y - y : float(y_int + 1) - y;
          float x = low_x;
          int x_int = int(std::floor(x));
          while (x < high_x) {
            const int x_index = (x_int + in_w) % in_w;
            const float x_percent = high_x < float(x_int + 1) ? high_x - x : float(x_int + 1) - x;
            const float percent = x_percent * y_percent;
            area += percent;
            for (int k = 0; k < kComponents; ++k)
              totals[k] += float(data[(std::size_t(y_index) * in_w + x_index) * kComponents + k]) * percent;
            ++x_int;
            x = float(x_int);
          }
          ++y_int;
          y = float(y_int);
        }
        for (int k = 0; k < kComponents; ++k)
          out[(std::size_t(i) * out_w + j) * kComponents + k] = static_cast<unsigned short>((totals[k] + 0.5f) / area);
      }
    }
  }
  Texture8 result{out_w, out_h, std::vector<std::uint8_t>(out.size())};
  for (std::size_t k = 0; k < out.size(); ++k) result.rgba[k] = static_cast<std::uint8_t>(out[k] >> 8);
  return result;
}

Vec2 latLongMapping(const Vec3& p) {
  double turn = std::atan2(double(p.y), double(p.x)) / (2 * kPi);
  if (turn < 0) turn += 1;
  if (mistake("LatLongLongitudeReversed") && turn > 0) turn = 1 - turn;  // atan2(x, y): the globe mirrored
  float s = static_cast<float>(turn);
  if (s >= 1.0f) s = 0.0f;  // after rounding to float: 1 - 1e-9 becomes 1.0f
  const double z = std::clamp(double(p.z), -1.0, 1.0);
  return {s, static_cast<float>(0.5 + std::asin(z) / kPi)};
}

Color4 textureEnvironment(EnvMode mode, const Color4& f, const Color4& c) {
  switch (mode) {
    case EnvMode::Modulate: return mistake("ModulateIgnoresFragment") ? c : f * c;
    case EnvMode::Replace: return c;
    case EnvMode::Decal: return {Vec3(f) * (1 - c.a) + Vec3(c) * c.a, f.a};
  }
  return f;
}

CubeFace cubeMapFace(const Vec3& d, Vec2& st) {
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  CubeFace face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = (d.x >= 0) != mistake("CubeFaceXSignsSwapped") ? CubeFace::PositiveX : CubeFace::NegativeX;
    sc = d.x >= 0 ? -d.z : d.z, tc = -d.y, ma = ax;
  } else if (ay >= az) {
    face = d.y >= 0 ? CubeFace::PositiveY : CubeFace::NegativeY;
    sc = d.x, tc = d.y >= 0 ? d.z : -d.z, ma = ay;
  } else {
    face = d.z >= 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ;
    sc = d.z >= 0 ? d.x : -d.x, tc = -d.y, ma = az;
  }
  st = {(sc / ma + 1) / 2, (tc / ma + 1) / 2};
  return face;
}

int unpackRowStride(int width, int components, int alignment) {
  const int row = width * components;
  if (mistake("RowStrideIgnoresAlignment")) return row;  // right only where rows need no padding
  if (mistake("RowStrideRoundsDown")) return row / alignment * alignment;
  return (row + alignment - 1) / alignment * alignment;
}

Texture8 unpackPixels(const PixelRows& p) {
  Texture8 t;
  t.width = p.width;
  t.height = p.height;
  t.rgba.resize(std::size_t(p.width) * p.height * 4);
  // The padding counted as if it were pixels:
  const int stride = mistake("UnpackStrideIgnored") ? p.width * p.components
                                                    : unpackRowStride(p.width, p.components, p.alignment);
  for (int j = 0; j < p.height; ++j)
    for (int i = 0; i < p.width; ++i) {
      const std::uint8_t* pixel = &p.bytes[std::size_t(j) * stride + std::size_t(i) * p.components];
      std::uint8_t* texel = &t.rgba[(std::size_t(j) * p.width + i) * 4];
      for (int c = 0; c < 4; ++c) texel[c] = c < p.components ? pixel[c] : 255;
      if (mistake("UnpackReadsBgr") && p.components >= 3) std::swap(texel[0], texel[2]);
    }
  return t;
}

Vec3 reflectionVector(const Vec3& p, const Vec3& n) {
  // |p| in double: a position a float's square under- or overflows still has a direction.
  const double length = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
  const Vec3 u = mistake("ReflectionEyeNotNormalized") ? p
                 : length > 0                          ? Vec3(glm::dvec3(p) / length)
                                                       : Vec3(0);
  const float two_nu = 2 * glm::dot(n, u);
  return mistake("ReflectionVectorSignFlipped") ? u + two_nu * n : u - two_nu * n;
}

Vec2 sphereMapCoords(const Vec3& p, const Vec3& n) {
  const Vec3 r = reflectionVector(p, n);
  const float z = mistake("SphereMapWithoutPlusOne") ? r.z : r.z + 1;  // m = 2|r| = 2: an orthographic disk
  const float m = 2 * std::sqrt(r.x * r.x + r.y * r.y + z * z);
  if (m == 0) return {0.5f, 0.5f};  // r = (0, 0, -1): every s, t is as good; GL's shader gives the centre
  const float half = mistake("SphereMapNoHalfOffset") ? 0.0f : 0.5f;
  return {r.x / m + half, r.y / m + half};
}

unsigned createTexture(const std::vector<Texture8>& levels, const SamplerState& s) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t level = 0; level < levels.size(); ++level)
    glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA8, levels[level].width, levels[level].height, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, levels[level].rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size()) - 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, s.mag == Filter::Linear ? GL_LINEAR : GL_NEAREST);
  // Left out, GL's default NEAREST_MIPMAP_LINEAR applies (here: nearest within level 0).
  if (!mistake("MinFilterNotSet")) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glMinFilter(s.min, s.mip));
  if (!mistake("WrapModeNotSet")) {  // GL's default: GL_REPEAT both ways
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(s.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(s.wrap_t));
  }
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &s.border[0]);
  return name;
}

void setTextureEnvironment(EnvMode mode) {
  if (!mistake("TextureNotEnabled")) glEnable(GL_TEXTURE_2D);  // without it GL draws untextured
  const GLint env = mode == EnvMode::Modulate ? GL_MODULATE : mode == EnvMode::Replace ? GL_REPLACE : GL_DECAL;
  if (!mistake("EnvModeNotSet")) glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env);  // GL's default: MODULATE
}

void drawTexturedMesh(const Mesh& mesh) {
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    const Vec2& uv = mesh.texcoords[i];
    const bool late = mistake("TexCoordAfterVertex");  // each vertex then takes the previous vertex's (s, t)
    if (!late) glTexCoord2f(uv.x, uv.y);
    if (!mesh.normals.empty()) glNormal3f(mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
    glVertex3f(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    if (late) glTexCoord2f(uv.x, uv.y);
  }
  glEnd();
}

unsigned createCubeMap(const std::array<Texture8, 6>& faces) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (mistake("CubeMapFacesInReverse") ? 5 - f : f), 0, GL_RGBA8, faces[f].width, faces[f].height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, faces[f].rgba.data());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return name;
}

void uploadPixels(const PixelRows& p) {
  // Left at GL's default 4, rows written 1-, 2- or 8-aligned are read from the wrong place:
  if (!mistake("UnpackAlignmentNotSet"))
    glPixelStorei(GL_UNPACK_ALIGNMENT, mistake("UnpackAlignmentAlwaysOne") ? 1 : p.alignment);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, p.width, p.height, 0, p.components == 3 ? GL_RGB : GL_RGBA,
               GL_UNSIGNED_BYTE, p.bytes.data());
}

void setTexGen(TexGenMode mode) {
  if (mode == TexGenMode::None) {
    if (mistake("TexGenNeverDisabled")) return;  // the next object's glTexCoord is ignored
    for (GLenum coordinate : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
      glDisable(coordinate);
    return;
  }
  const GLint gl_mode = mode == TexGenMode::SphereMap ? GL_SPHERE_MAP : GL_REFLECTION_MAP;
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, gl_mode);
  glEnable(GL_TEXTURE_GEN_S);
  if (mistake("TexGenOnlyS")) return;  // t stays glTexCoord's, (0, 0) by default: one row of the texture
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, gl_mode);
  glEnable(GL_TEXTURE_GEN_T);
  // A sphere map has no r; a reflection map without it looks up (s, t, 0).
  if (mode == TexGenMode::SphereMap || mistake("ReflectionMapWithoutR")) return;
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, gl_mode);
  glEnable(GL_TEXTURE_GEN_R);
}

}  // namespace shadelab::ex03

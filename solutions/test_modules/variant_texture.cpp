// A correct exercise 03 written differently from the solutions (a legitimate
// variant, tests/e2e/variants_test.cpp):
//   - wrapIndex by a remainder fixed up once (m < 0 ? m + n : m), the mirror as
//     min(m, 2n - 1 - m), the border test as one unsigned comparison;
//   - a huge coordinate's floor reduced with fmod by the mirror period 2n beyond
//     2^52 (where every double is an integer), keeping its side of the texture;
//   - bilinear as two lerps along s and one along t, a + w (b - a);
//   - the mean of a 2x2 block as (column sum + column sum) * 0.25;
//   - the level of detail as half the log2 of the longer squared length, in double;
//   - MIPMAP_NEAREST's level as ceil(lambda - 1/2), MIPMAP_LINEAR's blend a lerp;
//   - gluScaleImage with each output row's and column's spans of input pixels
//     computed once, in the same float operations in the same order (bit for bit);
//   - nearestPowerOfTwo from the bits of n; t of the sphere map through acos;
//     DECAL as one fused multiply-add; cube-map coordinates by a reciprocal;
//   - the row stride as the remainder made up, rows unpacked with a moving pointer;
//   - the reflection vector by glm::reflect of u scaled by a reciprocal square
//     root; the sphere map's m as 2 |r + (0, 0, 1)|; glTexGen by a table of
//     coordinates.
// Each is equal in real arithmetic (or exactly equal, where GL is exact), so it
// must score full marks on every scene.
#include "shadelab/api/ex03_texture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

namespace shadelab::ex03 {

// Each file stands alone (it compiles when submitted as is): its helpers live
// here, not in a shared header.
namespace {

constexpr double kPi = 3.14159265358979323846;

GLenum beginMode(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::Quads: return GL_QUADS;
    case PrimitiveKind::Polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

// floor(u) as a texel index, NaN/Inf as 0. Up to 2^52 the cast is exact; beyond,
// floor(u) mod 2 size (all that repeat and mirror see) plus 2 size on its own
// side of the texture (all that the clamps see).
long long floorToIndex(double u, int size) {
  if (!std::isfinite(u)) return 0;
  const double f = std::floor(u);
  if (std::fabs(f) <= 0x1p52) return static_cast<long long>(f);
  const double period = 2.0 * size;
  const auto remainder = static_cast<long long>(std::fmod(f, period));  // exact, the sign of f
  return remainder + static_cast<long long>(f > 0 ? period : -period);
}

double coordinate(float v, int size) { return (std::isfinite(v) ? double(v) : 0.0) * size; }

Color4 texelOrBorder(const Texture& t, long long i, long long j, WrapMode ws, WrapMode wt, const Color4& border) {
  const int x = wrapIndex(i, t.width, ws), y = wrapIndex(j, t.height, wt);
  return x < 0 || y < 0 ? border : t.texel(x, y);
}

Color4 lerp(const Color4& a, const Color4& b, float w) { return a + w * (b - a); }

Color4 filtered(Filter filter, const Texture& t, const Vec2& st, const SamplerState& s) {
  if (filter == Filter::Linear) return sampleBilinear(t, st, s.wrap_s, s.wrap_t, s.border);
  return sampleNearest(t, st, s.wrap_s, s.wrap_t, s.border);
}

// The input pixels an output pixel of gluScaleImage covers along one axis, with
// the share of each: GLU's own float operations, in its order.
struct Span {
  int index;
  float share;
};
std::vector<std::vector<Span>> boxSpans(int in, int out) {
  const float conv = float(in) / float(out), half = conv / 2;
  std::vector<std::vector<Span>> spans(static_cast<std::size_t>(out));
  for (int o = 0; o < out; ++o) {
    const float centre = conv * (float(o) + 0.5f);
    const float low = in > out ? centre - half : centre - 0.5f;
    const float high = in > out ? centre + half : centre + 0.5f;
    int whole = int(std::floor(low));
    for (float at = low; at < high; at = float(++whole)) {
      const float next = float(whole + 1);
      spans[o].push_back({((whole % in) + in) % in, high < next ? high - at : next - at});
    }
  }
  return spans;
}

GLint glWrap(WrapMode mode) {
  static constexpr GLint kModes[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER};
  return kModes[static_cast<int>(mode)];
}

GLint glMinFilter(Filter min, MipFilter mip) {
  static constexpr GLint kFilters[3][2] = {{GL_NEAREST, GL_LINEAR},
                                           {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST},
                                           {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR}};
  return kFilters[static_cast<int>(mip)][min == Filter::Linear ? 1 : 0];
}

}  // namespace

int wrapIndex(long long i, int size, WrapMode mode) {
  const long long n = size;
  switch (mode) {
    case WrapMode::Repeat: {
      const long long m = i % n;
      return static_cast<int>(m < 0 ? m + n : m);
    }
    case WrapMode::ClampToEdge: return static_cast<int>(i < 0 ? 0 : i >= n ? n - 1 : i);
    case WrapMode::MirroredRepeat: {
      const long long period = 2 * n;
      long long m = i % period;
      if (m < 0) m += period;
      return static_cast<int>(std::min(m, period - 1 - m));
    }
    case WrapMode::ClampToBorder:
      return static_cast<unsigned long long>(i) < static_cast<unsigned long long>(n) ? static_cast<int>(i) : -1;
  }
  return 0;
}

Color4 sampleNearest(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  return texelOrBorder(t, floorToIndex(coordinate(st.x, t.width), t.width),
                       floorToIndex(coordinate(st.y, t.height), t.height), ws, wt, border);
}

Color4 sampleBilinear(const Texture& t, const Vec2& st, WrapMode ws, WrapMode wt, const Color4& border) {
  const double u = coordinate(st.x, t.width) - 0.5, v = coordinate(st.y, t.height) - 0.5;
  const long long i = floorToIndex(u, t.width), j = floorToIndex(v, t.height);
  const float a = static_cast<float>(u - std::floor(u)), b = static_cast<float>(v - std::floor(v));
  const Color4 bottom = lerp(texelOrBorder(t, i, j, ws, wt, border), texelOrBorder(t, i + 1, j, ws, wt, border), a);
  const Color4 top =
      lerp(texelOrBorder(t, i, j + 1, ws, wt, border), texelOrBorder(t, i + 1, j + 1, ws, wt, border), a);
  return lerp(bottom, top, b);
}

Texture halveTexture(const Texture& level) {
  const bool pair_x = level.width > 1, pair_y = level.height > 1;
  Texture out{std::max(1, level.width / 2), std::max(1, level.height / 2), {}};
  out.texels.reserve(static_cast<std::size_t>(out.width) * out.height);
  const float weight = pair_x && pair_y ? 0.25f : pair_x || pair_y ? 0.5f : 1.0f;  // exact reciprocals
  for (int j = 0; j < out.height; ++j)
    for (int i = 0; i < out.width; ++i) {
      const int x = pair_x ? 2 * i : i, y = pair_y ? 2 * j : j;
      auto column = [&](int cx) { return pair_y ? level.texel(cx, y) + level.texel(cx, y + 1) : level.texel(cx, y); };
      const Color4 sum = pair_x ? column(x) + column(x + 1) : column(x);
      out.texels.push_back(sum * weight);
    }
  return out;
}

float levelOfDetail(const Vec2& dx, const Vec2& dy, int width, int height) {
  auto squared = [&](const Vec2& d) {
    const double s = double(d.x) * width, t = double(d.y) * height;
    return s * s + t * t;
  };
  return static_cast<float>(0.5 * std::log2(std::max(squared(dx), squared(dy))));
}

Color4 sampleTexture(const std::vector<Texture>& levels, const SamplerState& s, const Vec2& st, float lambda) {
  if (!(lambda > 0.0f)) return filtered(s.mag, levels.front(), st, s);  // magnification (NaN too)
  const int last = static_cast<int>(levels.size()) - 1;
  switch (s.mip) {
    case MipFilter::None: break;
    case MipFilter::Nearest: {
      if (lambda <= 0.5f) break;
      const float level = std::ceil(lambda - 0.5f);  // = ceil(lambda + 1/2) - 1
      return filtered(s.min, levels[level >= float(last) ? last : static_cast<int>(level)], st, s);
    }
    case MipFilter::Linear: {
      if (lambda >= float(last)) return filtered(s.min, levels[last], st, s);
      const int d = static_cast<int>(lambda);  // floor: lambda > 0
      return lerp(filtered(s.min, levels[d], st, s), filtered(s.min, levels[d + 1], st, s), lambda - float(d));
    }
  }
  return filtered(s.min, levels.front(), st, s);
}

int nearestPowerOfTwo(int n) {
  const auto bits = static_cast<unsigned>(n);
  const unsigned power = std::bit_floor(bits);
  const bool next_bit_set = (bits & (power >> 1)) != 0;  // n >= 1.5 power
  return static_cast<int>(next_bit_set ? 2LL * power : power);
}

Texture8 scaleImage(const Texture8& in, int out_w, int out_h) {
  constexpr int kComponents = 4;
  std::vector<unsigned short> wide(in.rgba.size());  // GLU's 16 bits: b * 257
  std::transform(in.rgba.begin(), in.rgba.end(), wide.begin(),
                 [](std::uint8_t b) { return static_cast<unsigned short>((b << 8) | b); });
  auto input = [&](int row, int column, int k) {
    return wide[(std::size_t(row) * in.width + column) * kComponents + k];
  };
  Texture8 result{out_w, out_h, std::vector<std::uint8_t>(std::size_t(out_w) * out_h * kComponents)};
  auto store = [&](int row, int column, int k, unsigned value) {
    result.rgba[(std::size_t(row) * out_w + column) * kComponents + k] = static_cast<std::uint8_t>(value >> 8);
  };
  if (in.width == 2 * out_w && in.height == 2 * out_h) {  // GLU's halveImage: rounded integer mean
    for (int i = 0; i < out_h; ++i)
      for (int j = 0; j < out_w; ++j)
        for (int k = 0; k < kComponents; ++k)
          store(i, j, k,
                unsigned(input(2 * i, 2 * j, k) + input(2 * i, 2 * j + 1, k) + input(2 * i + 1, 2 * j, k) +
                         input(2 * i + 1, 2 * j + 1, k) + 2) >> 2);
    return result;
  }
  const auto rows = boxSpans(in.height, out_h), columns = boxSpans(in.width, out_w);
  for (int i = 0; i < out_h; ++i)
    for (int j = 0; j < out_w; ++j) {
      float totals[kComponents] = {0, 0, 0, 0};
      float area = 0;
      for (const Span& y : rows[i])
        for (const Span& x : columns[j]) {
          const float share = x.share * y.share;
          area += share;
          for (int k = 0; k < kComponents; ++k) totals[k] += float(input(y.index, x.index, k)) * share;
        }
      for (int k = 0; k < kComponents; ++k)
        store(i, j, k, static_cast<unsigned short>((totals[k] + 0.5f) / area));
    }
  return result;
}

Vec2 latLongMapping(const Vec3& p) {
  double angle = std::atan2(double(p.y), double(p.x));
  if (angle < 0) angle += 2 * kPi;
  float s = static_cast<float>(angle / (2 * kPi));
  if (s >= 1.0f) s = 0.0f;  // an angle just below 2 pi rounds to 1.0f
  const double z = std::min(std::max(double(p.z), -1.0), 1.0);
  return {s, static_cast<float>(1.0 - std::acos(z) / kPi)};  // 0.5 + asin(z) / pi
}

Color4 textureEnvironment(EnvMode mode, const Color4& f, const Color4& c) {
  switch (mode) {
    case EnvMode::Replace: return c;
    case EnvMode::Decal: {
      const float keep = 1.0f - c.a;  // c.rgb c.a + f.rgb (1 - c.a): exact at c.a = 0 and 1
      return {std::fma(c.r, c.a, f.r * keep), std::fma(c.g, c.a, f.g * keep), std::fma(c.b, c.a, f.b * keep), f.a};
    }
    case EnvMode::Modulate: break;
  }
  return {f.r * c.r, f.g * c.g, f.b * c.b, f.a * c.a};
}

CubeFace cubeMapFace(const Vec3& d, Vec2& st) {
  const Vec3 magnitude = glm::abs(d);
  int axis = 0;  // ties: x before y before z
  if (magnitude.y > magnitude[axis]) axis = 1;
  if (magnitude.z > magnitude[axis]) axis = 2;
  const bool positive = d[axis] >= 0;
  float sc = 0, tc = 0;
  switch (axis) {
    case 0: sc = positive ? -d.z : d.z, tc = -d.y; break;
    case 1: sc = d.x, tc = positive ? d.z : -d.z; break;
    default: sc = positive ? d.x : -d.x, tc = -d.y; break;
  }
  const float inverse = 1.0f / magnitude[axis];
  st = {0.5f * (sc * inverse) + 0.5f, 0.5f * (tc * inverse) + 0.5f};
  return static_cast<CubeFace>(2 * axis + (positive ? 0 : 1));
}

Vec3 reflectionVector(const Vec3& p, const Vec3& n) {
  const float length2 = glm::dot(p, p);
  if (length2 == 0) return Vec3(0);
  return glm::reflect(p * (1.0f / std::sqrt(length2)), n);  // I - 2 (N . I) N
}

Vec2 sphereMapCoords(const Vec3& p, const Vec3& n) {
  const Vec3 r = reflectionVector(p, n);
  const float half_m = glm::length(r + Vec3(0, 0, 1));
  if (half_m == 0) return {0.5f, 0.5f};
  return Vec2(0.5f) + Vec2(r.x, r.y) * (0.5f / half_m);
}

unsigned createTexture(const std::vector<Texture8>& levels, const SamplerState& s) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLint level = 0;
  for (const Texture8& image : levels)
    glTexImage2D(GL_TEXTURE_2D, level++, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
  const std::pair<GLenum, GLint> parameters[] = {
      {GL_TEXTURE_MAX_LEVEL, level - 1},  // the chain uploaded is complete
      {GL_TEXTURE_MAG_FILTER, s.mag == Filter::Linear ? GL_LINEAR : GL_NEAREST},
      {GL_TEXTURE_MIN_FILTER, glMinFilter(s.min, s.mip)},
      {GL_TEXTURE_WRAP_S, glWrap(s.wrap_s)},
      {GL_TEXTURE_WRAP_T, glWrap(s.wrap_t)}};
  for (const auto& [parameter, value] : parameters) glTexParameteri(GL_TEXTURE_2D, parameter, value);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, glm::value_ptr(s.border));
  return name;
}

void setTextureEnvironment(EnvMode mode) {
  glEnable(GL_TEXTURE_2D);
  static constexpr GLint kModes[] = {GL_MODULATE, GL_REPLACE, GL_DECAL};
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, kModes[static_cast<int>(mode)]);
}

void drawTexturedMesh(const Mesh& mesh) {
  const bool has_normals = !mesh.normals.empty();
  glBegin(beginMode(mesh.primitive));
  for (std::uint32_t i : mesh.indices) {
    glTexCoord2f(mesh.texcoords[i].s, mesh.texcoords[i].t);
    if (has_normals) glNormal3f(mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
    glVertex3f(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
  }
  glEnd();
}

unsigned createCubeMap(const std::array<Texture8, 6>& faces) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLenum target = GL_TEXTURE_CUBE_MAP_POSITIVE_X;
  for (const Texture8& face : faces)
    glTexImage2D(target++, 0, GL_RGBA8, face.width, face.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, face.rgba.data());
  for (GLenum filter : {GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, filter, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  return name;
}

void setTexGen(TexGenMode mode) {
  static constexpr std::pair<GLenum, GLenum> kCoordinates[] = {
      {GL_S, GL_TEXTURE_GEN_S}, {GL_T, GL_TEXTURE_GEN_T}, {GL_R, GL_TEXTURE_GEN_R}, {GL_Q, GL_TEXTURE_GEN_Q}};
  const int generated = mode == TexGenMode::None ? 0 : mode == TexGenMode::SphereMap ? 2 : 3;
  const GLint gl_mode = mode == TexGenMode::SphereMap ? GL_SPHERE_MAP : GL_REFLECTION_MAP;
  for (int k = 0; k < 4; ++k) {
    if (k < generated) {
      glTexGeni(kCoordinates[k].first, GL_TEXTURE_GEN_MODE, gl_mode);
      glEnable(kCoordinates[k].second);
    } else {
      glDisable(kCoordinates[k].second);
    }
  }
}

// The stride as the remainder made up to the alignment; rows unpacked with a
// moving pointer; the upload's format from the component count by table.
int unpackRowStride(int width, int components, int alignment) {
  const int row = width * components, rest = row % alignment;
  return rest == 0 ? row : row + (alignment - rest);
}

Texture8 unpackPixels(const PixelRows& pixels) {
  Texture8 out{pixels.width, pixels.height, {}};
  out.rgba.reserve(std::size_t(pixels.width) * pixels.height * 4);
  const std::size_t stride = unpackRowStride(pixels.width, pixels.components, pixels.alignment);
  for (int j = 0; j < pixels.height; ++j) {
    const std::uint8_t* in = pixels.bytes.data() + stride * j;
    for (int i = 0; i < pixels.width; ++i, in += pixels.components) {
      out.rgba.insert(out.rgba.end(), in, in + pixels.components);
      if (pixels.components == 3) out.rgba.push_back(255);
    }
  }
  return out;
}

void uploadPixels(const PixelRows& pixels) {
  static const GLenum kFormat[] = {0, GL_RED, GL_RG, GL_RGB, GL_RGBA};
  glPixelStorei(GL_UNPACK_ALIGNMENT, pixels.alignment);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, pixels.width, pixels.height, 0, kFormat[pixels.components],
               GL_UNSIGNED_BYTE, pixels.bytes.data());
}

}  // namespace shadelab::ex03

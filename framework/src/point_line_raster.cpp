// Framework internals: students need not read this.
#include "point_line_raster.h"

#include "shadelab/student_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadelab::detail {

std::vector<LineFragment> diamondExitFragments(Vec2 a, Vec2 b) {
  std::vector<LineFragment> out;
  const double x0 = a.x, y0 = a.y, dx = double(b.x) - x0, dy = double(b.y) - y0;
  if (dx == 0 && dy == 0) return out;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  // |x(t) - cx| + |y(t) - cy| over t in [0, 1] is convex and piecewise linear:
  // its least value is at an end or where a term changes sign.
  const auto distance = [&](double t, double cx, double cy) {
    return std::fabs(x0 + t * dx - cx) + std::fabs(y0 + t * dy - cy);
  };
  const auto produced = [&](int i, int j) {
    const double cx = i + 0.5, cy = j + 0.5;
    double least = std::min(distance(0, cx, cy), distance(1, cx, cy));
    for (const auto& [from, d, c] : {std::tuple{x0, dx, cx}, std::tuple{y0, dy, cy}})
      if (d != 0) {
        const double t = (c - from) / d;
        if (t > 0 && t < 1) least = std::min(least, distance(t, cx, cy));
      }
    return least < 0.5 && distance(1, cx, cy) >= 0.5;  // entered, and left: b is not inside
  };
  const double major0 = x_major ? x0 : y0, dmajor = x_major ? dx : dy;
  const double minor0 = x_major ? y0 : x0, dminor = x_major ? dy : dx;
  const int first = static_cast<int>(std::floor(std::min(major0, major0 + dmajor))) - 1;
  const int last = static_cast<int>(std::floor(std::max(major0, major0 + dmajor))) + 1;
  for (int k = first; k <= last; ++k) {
    const double t = (k + 0.5 - major0) / dmajor;
    const double minor = minor0 + t * dminor;
    const int m = static_cast<int>(std::floor(minor));
    for (int j = m - 1; j <= m + 1; ++j) {
      const int x = x_major ? k : j, y = x_major ? j : k;
      if (produced(x, y)) out.push_back({x, y, minor, std::clamp(t, 0.0, 1.0)});
    }
  }
  return out;
}

std::vector<std::pair<float, float>> stippleDashes(Vec2 a, Vec2 b, int& counter,
                                                   const std::function<bool(int)>& draws) {
  std::vector<std::pair<float, float>> dashes;
  const float length = std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y));
  if (!(length > 0) || !std::isfinite(length)) return dashes;
  const int units = static_cast<int>(std::ceil(length));
  bool on = false;
  float start = 0;
  for (int i = 0; i < units; ++i) {
    const bool now = draws(counter++);
    if (now && !on) start = static_cast<float>(i);
    if (!now && on) dashes.emplace_back(start / length, static_cast<float>(i) / length);
    on = now;
  }
  if (on) dashes.emplace_back(start / length, 1.0f);
  return dashes;
}

namespace {

struct WindowVertex {
  Vec2 xy;
  float z;
};

// The framebuffer the objects draw into: GL's window coordinates (row 0 at the
// bottom) over the Image's rows (row 0 at the top), with a depth buffer.
class Target {
 public:
  Target(const Scene& scene)
      : image_(scene.width, scene.height, scene.background),
        depth_(std::size_t(scene.width) * std::size_t(scene.height), 1.0f) {}

  // Pixels [x0, x1) x [y0, y1), clipped to the image.
  void fill(int x0, int y0, int x1, int y1, float z, const Color4& color) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, image_.width), y1 = std::min(y1, image_.height);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        float& stored = depth_[std::size_t(y) * std::size_t(image_.width) + std::size_t(x)];
        if (!(z <= stored)) continue;  // GL_LEQUAL
        stored = z;
        image_.set(x, image_.height - 1 - y, color);
      }
  }
  Image take() { return std::move(image_); }

 private:
  Image image_;
  std::vector<float> depth_;
};

class Rasteriser {
 public:
  Rasteriser(const Scene& scene, const Ex01Table& ex) : scene_(scene), ex_(ex), target_(scene) {}

  void draw(const Object& object) {
    const Mat4 mvp = scene_.camera.projectionMatrix() * scene_.camera.viewMatrix() * object.transform.matrix();
    std::vector<Vec4> clip;
    for (const Vec3& p : object.mesh.positions) clip.push_back(mvp * Vec4(p, 1));
    color_ = object.color;
    if (object.point_size) {
      for (const Vec4& c : clip) point(c, *object.point_size);
    } else if (object.lines) {
      lines(clip, *object.lines);
    } else {
      polygons(object.mesh, clip, object.polygon_mode, object.polygon_mode_size);
    }
  }
  Image take() { return target_.take(); }

 private:
  WindowVertex toWindow(const Vec4& c) const {
    const Vec3 ndc = Vec3(c) / c.w;
    return {{(ndc.x + 1) * 0.5f * float(scene_.width), (ndc.y + 1) * 0.5f * float(scene_.height)},
            (ndc.z + 1) * 0.5f};
  }
  static bool inside(const Vec4& c) {
    return c.w > 0 && std::fabs(c.x) <= c.w && std::fabs(c.y) <= c.w && std::fabs(c.z) <= c.w;
  }

  // GL clips a point by its vertex: outside the view volume, none of it is drawn.
  void point(const Vec4& clip, float size) {
    if (!inside(clip)) return;
    const WindowVertex v = toWindow(clip);
    const ex01::PixelRect r = ex_.pointSquare(v.xy, size);
    target_.fill(r.x0, r.y0, r.x1, r.y1, v.z, color_);
  }

  void lines(const std::vector<Vec4>& clip, const ex01::LineStyle& style) {
    int counter = 0;  // reset by glBegin, and for each pair of GL_LINES
    const std::size_t n = clip.size();
    const bool pairs = style.kind == ex01::LineKind::Lines;
    const std::size_t segments = pairs ? n / 2 : style.kind == ex01::LineKind::LineLoop ? n : n - 1;
    for (std::size_t s = 0; s < segments; ++s) {
      const std::size_t a = pairs ? 2 * s : s, b = pairs ? 2 * s + 1 : (s + 1) % n;
      if (pairs) counter = 0;
      segment(clip[a], clip[b], style, counter);
    }
  }

  // A mesh's polygons as their edges (each an independent line) or corners.
  void polygons(const Mesh& mesh, const std::vector<Vec4>& clip, ex01::PolygonMode mode, float size) {
    const std::size_t per = mesh.verticesPerPrimitive();
    const ex01::LineStyle edge{.kind = ex01::LineKind::Lines, .width = size};
    for (std::size_t p = 0; p < mesh.primitiveCount(); ++p)
      for (std::size_t k = 0; k < per; ++k) {
        const Vec4& v = clip[mesh.indices[p * per + k]];
        if (mode == ex01::PolygonMode::Point) {
          point(v, size);
        } else {
          int counter = 0;
          segment(v, clip[mesh.indices[p * per + (k + 1) % per]], edge, counter);
        }
      }
  }

  void segment(Vec4 a, Vec4 b, const ex01::LineStyle& style, int& counter) {
    if (!clipSegment(a, b)) return;
    const WindowVertex wa = toWindow(a), wb = toWindow(b);
    if (!style.stippled) return dash(wa, wb, 0, 1, style.width);
    const auto draws = [&](int c) { return ex_.stippleDraws(style.stipple, c); };
    for (const auto& [t0, t1] : stippleDashes(wa.xy, wb.xy, counter, draws)) dash(wa, wb, t0, t1, style.width);
  }

  // The part [t0, t1] of the segment a -> b, `width` pixels wide.
  void dash(const WindowVertex& a, const WindowVertex& b, float t0, float t1, float width) {
    const Vec2 from = a.xy + t0 * (b.xy - a.xy), to = a.xy + t1 * (b.xy - a.xy);
    const bool x_major = std::fabs(b.xy.x - a.xy.x) >= std::fabs(b.xy.y - a.xy.y);
    for (const LineFragment& f : diamondExitFragments(from, to)) {
      // Any width under 1.5 is one pixel, the fragment itself: a one-pixel line
      // asks nothing of EX1.11, so a stipple scene grades EX1.10 alone.
      const ex01::PixelSpan span = width < 1.5f ? ex01::PixelSpan{x_major ? f.y : f.x, 1}
                                                : ex_.wideLineSpan(static_cast<float>(f.minor), width);
      const float z = a.z + (t0 + float(f.t) * (t1 - t0)) * (b.z - a.z);
      const long long end = static_cast<long long>(span.first) + std::max(span.count, 0);
      const int last = static_cast<int>(std::clamp<long long>(end, std::numeric_limits<int>::min(),
                                                              std::numeric_limits<int>::max()));
      if (x_major)
        target_.fill(f.x, span.first, f.x + 1, last, z, color_);
      else
        target_.fill(span.first, f.y, last, f.y + 1, z, color_);
    }
  }

  // Liang-Barsky against the view volume, in clip coordinates.
  static bool clipSegment(Vec4& a, Vec4& b) {
    float t0 = 0, t1 = 1;
    const Vec4 d = b - a;
    for (int axis = 0; axis < 3; ++axis)
      for (const float sign : {1.0f, -1.0f}) {
        // inside: w - sign * coordinate >= 0
        const float p = a.w - sign * a[axis], q = d.w - sign * d[axis];
        if (q == 0) {
          if (p < 0) return false;
        } else {
          const float t = -p / q;
          if (q < 0) t1 = std::min(t1, t);
          else t0 = std::max(t0, t);
        }
      }
    if (t0 > t1) return false;
    const Vec4 from = a + t0 * d, to = a + t1 * d;
    a = from, b = to;
    return true;
  }

  const Scene& scene_;
  const Ex01Table& ex_;
  Target target_;
  Color4 color_{1, 1, 1, 1};
};

}  // namespace

Image rasterizePointsAndLines(const Scene& scene, const Ex01Table& ex) {
  Rasteriser rasteriser(scene, ex);
  for (const Object& object : scene.objects) rasteriser.draw(object);
  return rasteriser.take();
}

}  // namespace shadelab::detail

// EX3.9 latLongMapping: longitude and latitude as (s, t), s in [0, 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "shadelab/meshes.h"
#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// The distance of s to e on the circle [0, 1).
double circular(double s, double e) {
  const double d = std::fabs(s - e);
  return std::min(d, 1 - d);
}

void expectSphere(const Ex03Table& ex03, const Vec3& p, double s, double t, double tol, const std::string& why) {
  const Vec2 got = ex03.latLongMapping(p);
  const bool in_range = got.x >= 0.0f && got.x < 1.0f;
  const bool ok = in_range && circular(got.x, s) <= tol && std::fabs(got.y - t) <= tol;
  // s within 1e-6 of 1 would print as 1: print it as 1 - d (and 0 is as right, on the circle).
  const std::string s_text = s > 1 - 1e-6 ? "1 - " + str(1 - s) + " (or 0)" : str(s);
  EXPECT_TRUE(ok) << "latLongMapping(" << str(p) << ") returned " << str(got) << ", expected (" << s_text << ", "
                  << str(t) << ") within " << str(tol) << (in_range ? "" : "; s must lie in [0, 1)") << " [" << why
                  << "]";
}

EX03_TEST(EX3_9_latLongMapping, PolesAndEquator) {
  expectSphere(ex03, {1, 0, 0}, 0, 0.5, 1e-6, "+x: longitude 0, the equator");
  expectSphere(ex03, {0, 1, 0}, 0.25, 0.5, 1e-6, "+y: a quarter turn");
  expectSphere(ex03, {-1, 0, 0}, 0.5, 0.5, 1e-6, "-x: half a turn (atan2(0, -1) = pi)");
  expectSphere(ex03, {-1, -0.0f, 0}, 0.5, 0.5, 1e-6, "-x with y = -0: atan2(-0, -1) = -pi, moved to 0.5");
  expectSphere(ex03, {0, -1, 0}, 0.75, 0.5, 1e-6, "-y: atan2 = -pi/2, moved into [0, 1): 0.75");
  expectSphere(ex03, {0, 0, 1}, 0, 1, 1e-6, "the north pole: t = 1 (s = atan2(0, 0) / 2 pi = 0)");
  expectSphere(ex03, {0, 0, -1}, 0, 0, 1e-6, "the south pole: t = 0");
  const float h = static_cast<float>(std::sqrt(0.5));
  expectSphere(ex03, {h, h, 0}, 0.125, 0.5, 1e-6, "45 degrees: s = 1/8");
  expectSphere(ex03, {h, -h, 0}, 0.875, 0.5, 1e-6, "-45 degrees: s = 7/8");
  expectSphere(ex03, {h, 0, h}, 0, 0.75, 1e-6, "latitude 45 degrees north: t = 3/4");
  expectSphere(ex03, {0, -h, -h}, 0.75, 0.25, 1e-6, "latitude 45 degrees south on -y: (3/4, 1/4)");
}

// A tiny negative y: s = 1 - tiny, which in float is 1.0 unless the result is
// moved into [0, 1) after the rounding (0 and 0.99999994 are both right).
EX03_TEST(EX3_9_latLongMapping, SIsAlwaysBelowOne) {
  for (float y : {-1e-30f, -1e-10f, -1e-8f, -1e-7f, -2e-7f, -1e-6f, -Limits::denorm_min(), -0.0f}) {
    const Vec3 p(1, y, 0);
    const double s = std::atan2(double(y), 1.0) / (2 * kPi);
    expectSphere(ex03, p, s < 0 ? s + 1 : s, 0.5, 1e-6, "just below the +x axis: s just below 1, but in [0, 1)");
    const Vec3 q(-1, y, 0);
    expectSphere(ex03, q, 0.5 + std::fabs(double(y)) / (2 * kPi), 0.5, 1e-6, "just below the -x axis");
  }
  for (int n = 0; n < 2000; ++n) {
    const double a = (n % 2 == 0 ? uniform(-1, 1) : uniform(-1e-6f, 1e-6f)) * kPi;
    const float c = float(std::cos(a)), si = float(std::sin(a));
    const double s = std::atan2(double(si), double(c)) / (2 * kPi);
    expectSphere(ex03, {c, si, 0}, s < 0 ? s + 1 : s, 0.5, 1e-6, "around the equator");
  }
}

EX03_TEST(EX3_9_latLongMapping, MatchesTheUvSphere) {
  for (const auto& [stacks, slices] : {std::pair{16, 24}, std::pair{7, 5}, std::pair{64, 128}}) {
    const Mesh sphere = meshes::uvSphere(stacks, slices);
    int failures = 0;
    for (std::size_t k = 0; k < sphere.positions.size() && failures < 5; ++k) {
      const Vec2 uv = sphere.texcoords[k];
      if (uv.x == 1.0f || uv.y == 0.0f || uv.y == 1.0f) continue;  // the seam column and the poles
      const Vec2 got = ex03.latLongMapping(sphere.positions[k]);
      const bool ok = got.x >= 0.0f && got.x < 1.0f && std::fabs(got.x - uv.x) <= 1e-5 &&
                      std::fabs(got.y - uv.y) <= 1e-5;
      if (!ok) ++failures;
      EXPECT_TRUE(ok) << "latLongMapping(" << str(sphere.positions[k]) << ") returned " << str(got)
                      << ", expected the texcoord " << str(uv) << " of meshes::uvSphere(" << stacks << ", " << slices
                      << ") vertex " << k << " within 1e-5";
    }
  }
}

EX03_TEST(EX3_9_latLongMapping, RandomPointsMatchFormula) {
  for (int n = 0; n < 1000; ++n) {
    glm::dvec3 d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const double length = glm::length(d);
    if (length < 0.1 || length > 1) continue;
    const Vec3 p(d / length);
    double s = std::atan2(double(p.y), double(p.x)) / (2 * kPi);
    if (s < 0) s += 1;
    const double t = 0.5 + std::asin(std::clamp(double(p.z), -1.0, 1.0)) / kPi;
    expectSphere(ex03, p, s, t, 2e-6, "s = atan2(y, x) / 2 pi in [0, 1), t = 1/2 + asin(z) / pi");
  }
}

}  // namespace
}  // namespace shadelab::texture_test

#include "shadelab/grader/colour_difference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace shadelab::grader {

namespace {

constexpr double kPi = 3.14159265358979323846;

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

double degrees(double radians) { return radians * 180 / kPi; }
double radians(double degrees) { return degrees * kPi / 180; }

// The hue angle in degrees, [0, 360); 0 where a = b = 0 (the formula's convention).
double hue(double b, double a) {
  if (a == 0 && b == 0) return 0;
  const double h = degrees(std::atan2(b, a));
  return h < 0 ? h + 360 : h;
}

}  // namespace

Lab labFromSrgb(double r, double g, double b) {
  const double R = linear(std::clamp(r, 0.0, 1.0)), G = linear(std::clamp(g, 0.0, 1.0)),
               B = linear(std::clamp(b, 0.0, 1.0));
  // sRGB primaries to XYZ, divided by the D65 white (0.95047, 1, 1.08883).
  const double x = (0.4124564 * R + 0.3575761 * G + 0.1804375 * B) / 0.95047;
  const double y = 0.2126729 * R + 0.7151522 * G + 0.0721750 * B;
  const double z = (0.0193339 * R + 0.1191920 * G + 0.9503041 * B) / 1.08883;
  const double fx = labF(x), fy = labF(y), fz = labF(z);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double ciede2000(const Lab& p, const Lab& q) {
  const double c1 = std::hypot(p.a, p.b), c2 = std::hypot(q.a, q.b);
  const double c_mean7 = std::pow((c1 + c2) / 2, 7);
  const double g = 0.5 * (1 - std::sqrt(c_mean7 / (c_mean7 + std::pow(25.0, 7))));
  const double a1 = (1 + g) * p.a, a2 = (1 + g) * q.a;
  const double c1p = std::hypot(a1, p.b), c2p = std::hypot(a2, q.b);
  const double h1 = hue(p.b, a1), h2 = hue(q.b, a2);

  const double dl = q.l - p.l, dc = c2p - c1p;
  double dh = 0;
  if (c1p * c2p != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double dH = 2 * std::sqrt(c1p * c2p) * std::sin(radians(dh / 2));

  const double l_mean = (p.l + q.l) / 2, c_mean = (c1p + c2p) / 2;
  double h_mean = h1 + h2;
  if (c1p * c2p != 0) {
    if (std::abs(h1 - h2) <= 180) h_mean /= 2;
    else h_mean = h_mean < 360 ? (h_mean + 360) / 2 : (h_mean - 360) / 2;
  }
  const double t = 1 - 0.17 * std::cos(radians(h_mean - 30)) + 0.24 * std::cos(radians(2 * h_mean)) +
                   0.32 * std::cos(radians(3 * h_mean + 6)) - 0.20 * std::cos(radians(4 * h_mean - 63));
  const double l50 = (l_mean - 50) * (l_mean - 50);
  const double sl = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  const double sc = 1 + 0.045 * c_mean;
  const double sh = 1 + 0.015 * c_mean * t;
  const double c_mean_p7 = std::pow(c_mean, 7);
  const double rc = 2 * std::sqrt(c_mean_p7 / (c_mean_p7 + std::pow(25.0, 7)));
  const double d_theta = 30 * std::exp(-((h_mean - 275) / 25) * ((h_mean - 275) / 25));
  const double rt = -std::sin(radians(2 * d_theta)) * rc;
  const double L = dl / sl, C = dc / sc, H = dH / sh;
  return std::sqrt(L * L + C * C + H * H + rt * C * H);
}

std::vector<double> pixelColourDifferences(const Image& actual, const Image& expected) {
  if (actual.width != expected.width || actual.height != expected.height)
    throw std::invalid_argument("colourDifference: the images differ in size");
  std::vector<double> differences;
  differences.reserve(static_cast<std::size_t>(actual.width) * actual.height);
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const float* a = actual.at(x, y);
      const float* e = expected.at(x, y);
      const bool same = a[0] == e[0] && a[1] == e[1] && a[2] == e[2];
      differences.push_back(same ? 0 : ciede2000(labFromSrgb(a[0], a[1], a[2]), labFromSrgb(e[0], e[1], e[2])));
    }
  return differences;
}

ColourDifference colourDifference(const Image& actual, const Image& expected) {
  return summarise(pixelColourDifferences(actual, expected));
}

ColourDifference summarise(std::vector<double> differences) {
  ColourDifference d;
  if (differences.empty()) return d;
  double sum = 0;
  for (double v : differences) sum += v, d.max = std::max(d.max, v);
  d.mean = sum / differences.size();
  const std::size_t k = std::min(differences.size() - 1, static_cast<std::size_t>(0.95 * differences.size()));
  std::nth_element(differences.begin(), differences.begin() + k, differences.end());
  d.p95 = differences[k];
  return d;
}

}  // namespace shadelab::grader

#include "shadelab/grader/envelope.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

class Nudger {
 public:
  Nudger(const std::string& name, int variant)
      : rng_(static_cast<std::uint32_t>(std::hash<std::string>{}(name)) * 2654435761u + static_cast<std::uint32_t>(variant)) {}
  float operator()(float x) {
    // The engine's own output only: std::mt19937 is specified to the bit, the
    // standard distributions are not, and the envelope must be the same on
    // every machine that checks it.
    const std::uint32_t r = rng_();
    const int ulps = 1 + int(r % 4);
    const float toward = (r >> 8) & 1 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
    for (int i = 0; i < ulps; ++i) x = std::nextafter(x, toward);
    return x;
  }
  template <typename V> void all(V& v) {
    for (int i = 0; i < V::length(); ++i) v[i] = (*this)(v[i]);
  }

 private:
  std::mt19937 rng_;
};

}  // namespace

Scene perturbedScene(const Scene& scene, int variant) {
  Scene out = scene;
  Nudger nudge(scene.name, variant);
  for (Object& o : out.objects) {
    for (Vec3& n : o.mesh.normals) nudge.all(n);
    for (Vec2& t : o.mesh.texcoords) nudge.all(t);
  }
  for (Light& l : out.lights) {
    for (int i = 0; i < 3; ++i) l.position[i] = nudge(l.position[i]);  // w stays: it says which kind of light
    nudge.all(l.spot_direction);
  }
  return out;
}

fs::path envelopeFile(const SceneEntry& entry) {
  return entry.reference.parent_path() / "envelopes" / (entry.name + ".png");
}

Image envelopeFrom(const Image& reference, const std::vector<Image>& variants) {
  Image slack(reference.width, reference.height, {0, 0, 0, 1});
  for (const Image& v : variants) {
    if (v.width != reference.width || v.height != reference.height) continue;
    for (int y = 0; y < reference.height; ++y)
      for (int x = 0; x < reference.width; ++x) {
        int d = 0;
        for (int ch = 0; ch < 4; ++ch)
          d = std::max(d, std::abs(int(toUnorm8(v.at(x, y)[ch])) - int(toUnorm8(reference.at(x, y)[ch]))));
        float* s = slack.at(x, y);
        const float k = std::max(s[0], float(d) / 255.0f);
        s[0] = s[1] = s[2] = k;
      }
  }
  return slack;
}

bool codeVariantRunsHere(const CodeVariant& variant) {
#if defined(__x86_64__) || defined(__i386__)
  return !variant.needs_fma || __builtin_cpu_supports("fma");
#else
  (void)variant;
  return false;  // both variants are built for x86 only
#endif
}

bool covers(const Image& outer, const Image& inner) {
  if (inner.empty()) return true;
  if (outer.empty()) return stiffPixels(inner) == 0;
  if (outer.width != inner.width || outer.height != inner.height) return false;
  for (std::size_t i = 0; i < inner.pixels.size(); i += 4)
    if (toUnorm8(inner.pixels[i]) > toUnorm8(outer.pixels[i])) return false;
  return true;
}

long stiffPixels(const Image& envelope, int steps) {
  long n = 0;
  for (std::size_t i = 0; i < envelope.pixels.size(); i += 4) n += toUnorm8(envelope.pixels[i]) > steps;
  return n;
}

Image stiffOverlay(const Image& reference, const Image& envelope, int threshold) {
  Image out(reference.width, reference.height, {0, 0, 0, 1});
  const bool sized = envelope.width == reference.width && envelope.height == reference.height;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      const float* r = reference.at(x, y);
      float* o = out.at(x, y);
      const int slack = sized ? toUnorm8(envelope.at(x, y)[0]) : 0;
      if (slack > threshold) {
        const float k = 0.6f + 0.4f * std::min(1.0f, float(slack) / 64.0f);
        o[0] = k, o[1] = 0, o[2] = k;
      } else {
        for (int ch = 0; ch < 3; ++ch) o[ch] = r[ch] / 3.0f;
      }
    }
  return out;
}

Image loadEnvelope(const SceneEntry& entry) {
  const fs::path file = envelopeFile(entry);
  std::error_code error;
  return fs::exists(file, error) ? readImage(file) : Image();
}

}  // namespace shadelab::grader

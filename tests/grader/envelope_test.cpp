// Acceptance envelopes (shadelab/grader/envelope.h, docs/grading.md
// "Envelopes"): the slack they give, and the perturbation that makes them.
#include "shadelab/grader/compare.h"
#include "shadelab/grader/envelope.h"

#include <gtest/gtest.h>

using namespace shadelab;
using namespace shadelab::grader;

namespace {

// A 16x16 grey image with `count` pixels made brighter by `by` steps.
Image brighter(int count, int by) {
  Image image(16, 16, {0.5f, 0.5f, 0.5f, 1});
  for (int i = 0; i < count; ++i) {
    float* p = image.at(i % 16, i / 16);
    p[0] = float(toUnorm8(p[0]) + by) / 255.0f;
  }
  return image;
}

Tolerance exact() {
  Tolerance t;
  t.channel_threshold = 1;
  t.position_tolerance = 0;
  t.max_failing_fraction = 0;
  return t;
}

}  // namespace

TEST(Envelope, SlackAcceptsWhatTheSolutionsThemselvesDoUnderPerturbation) {
  const Image expected = brighter(0, 0);
  const Image actual = brighter(10, 40);  // 10 pixels 40 steps off: a flipped highlight
  EXPECT_FALSE(compareImages(actual, expected, exact()).passed);
  // The solutions' perturbed renders flip the same 10 pixels: they are stiff.
  const Image envelope = envelopeFrom(expected, {brighter(10, 40)});
  EXPECT_EQ(stiffPixels(envelope), 10);
  EXPECT_EQ(stiffPixels(envelope, 40), 0);
  const Comparison c = compareImages(actual, expected, exact(), envelope);
  EXPECT_TRUE(c.passed) << c.reason;
  EXPECT_EQ(c.stiff_pixels, 10);
  EXPECT_EQ(c.matched_max_error, 0) << "the error counted is what lies beyond the slack";
}

TEST(Envelope, ErrorBeyondTheSlackStillFailsAndSaysWhere) {
  const Image expected = brighter(0, 0);
  const Image envelope = envelopeFrom(expected, {brighter(10, 20)});
  const Comparison beyond = compareImages(brighter(10, 40), expected, exact(), envelope);
  EXPECT_FALSE(beyond.passed);
  EXPECT_EQ(beyond.matched_max_error, 20);
  EXPECT_EQ(beyond.failing_stiff_pixels, 10);
  EXPECT_NE(beyond.reason.find("all of them where the scene is stiff"), std::string::npos) << beyond.reason;
  // Elsewhere the envelope gives nothing.
  const Comparison elsewhere = compareImages(brighter(30, 40), expected, exact(), envelope);
  EXPECT_FALSE(elsewhere.passed);
  EXPECT_EQ(elsewhere.failing_pixels, 30);
  EXPECT_NE(elsewhere.reason.find("10 of them where the scene is stiff"), std::string::npos) << elsewhere.reason;
}

TEST(Envelope, AnEnvelopeOfAnotherSizeIsIgnored) {
  const Image expected = brighter(0, 0);
  const Comparison c = compareImages(brighter(10, 40), expected, exact(), Image(8, 8, {1, 1, 1, 1}));
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(c.stiff_pixels, 0);
}

TEST(Envelope, PerturbationMovesOnlyWhatStudentCodeReadsByAFewUlps) {
  Scene scene;
  scene.name = "probe";
  Object o;
  o.mesh.positions = {{1, 2, 3}};
  o.mesh.normals = {{0, 0, 1}};
  o.mesh.texcoords = {{0.25f, 0.75f}};
  scene.objects.push_back(o);
  Light light;
  light.position = {1, 2, 3, 0};
  light.spot_direction = {0, -1, 0};
  scene.lights.push_back(light);

  const Scene a = perturbedScene(scene, 0), again = perturbedScene(scene, 0), b = perturbedScene(scene, 1);
  EXPECT_EQ(a.objects[0].mesh.normals, again.objects[0].mesh.normals) << "deterministic";
  EXPECT_NE(a.objects[0].mesh.normals, b.objects[0].mesh.normals) << "variants differ";
  EXPECT_EQ(a.objects[0].mesh.positions, scene.objects[0].mesh.positions) << "geometry stays";
  EXPECT_EQ(a.lights[0].position.w, 0.0f) << "a directional light stays directional";
  for (int i = 0; i < 2; ++i) {
    const float was = scene.objects[0].mesh.texcoords[0][i], now = a.objects[0].mesh.texcoords[0][i];
    EXPECT_NE(now, was);
    EXPECT_LE(std::abs(now - was), 4 * (std::nextafter(was, 2.0f) - was)) << "at most 4 ulps";
  }
}

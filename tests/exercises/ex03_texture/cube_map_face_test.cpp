// EX3.11 cubeMapFace: GL's major-axis table, its signs and ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// GL's table in double: the face and st of a direction.
std::pair<CubeFace, glm::dvec2> cubeModel(const Vec3& d) {
  const double x = d.x, y = d.y, z = d.z, ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  CubeFace face;
  double sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = x >= 0 ? CubeFace::PositiveX : CubeFace::NegativeX;
    sc = x >= 0 ? -z : z, tc = -y, ma = ax;
  } else if (ay >= az) {
    face = y >= 0 ? CubeFace::PositiveY : CubeFace::NegativeY;
    sc = x, tc = y >= 0 ? z : -z, ma = ay;
  } else {
    face = z >= 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ;
    sc = z >= 0 ? x : -x, tc = -y, ma = az;
  }
  return {face, {(sc / ma + 1) / 2, (tc / ma + 1) / 2}};
}

void expectCube(const Ex03Table& ex03, const Vec3& d, CubeFace face, const glm::dvec2& st, const std::string& why) {
  Vec2 got_st(-7, -7);
  const CubeFace got = ex03.cubeMapFace(d, got_st);
  const bool ok = got == face && std::fabs(got_st.x - st.x) <= kBlendTol && std::fabs(got_st.y - st.y) <= kBlendTol;
  EXPECT_TRUE(ok) << "cubeMapFace(" << str(d) << ") returned " << str(got) << " with st = " << str(got_st)
                  << ", expected " << str(face) << " with st = (" << str(st.x) << ", " << str(st.y) << ") within "
                  << str(kBlendTol) << " [" << why << "]";
}

EX03_TEST(EX3_11_cubeMapFace, TheSixAxes) {
  const std::pair<Vec3, CubeFace> axes[] = {{{1, 0, 0}, CubeFace::PositiveX},  {{-1, 0, 0}, CubeFace::NegativeX},
                                            {{0, 1, 0}, CubeFace::PositiveY},  {{0, -1, 0}, CubeFace::NegativeY},
                                            {{0, 0, 1}, CubeFace::PositiveZ},  {{0, 0, -1}, CubeFace::NegativeZ}};
  for (const auto& [d, face] : axes) expectCube(ex03, d, face, {0.5, 0.5}, "an axis: the centre of its face");
}

EX03_TEST(EX3_11_cubeMapFace, TheTablesSigns) {
  // Off-axis directions, each component distinct, so a swapped or sign-flipped
  // sc or tc shows.
  expectCube(ex03, {1, 0.5f, -0.25f}, CubeFace::PositiveX, {(0.25 + 1) / 2, (-0.5 + 1) / 2},
             "+X: sc = -z = 0.25, tc = -y = -0.5, ma = 1");
  expectCube(ex03, {-1, 0.5f, -0.25f}, CubeFace::NegativeX, {(-0.25 + 1) / 2, (-0.5 + 1) / 2},
             "-X: sc = z = -0.25, tc = -y = -0.5, |ma| = 1");
  expectCube(ex03, {0.5f, 1, -0.25f}, CubeFace::PositiveY, {(0.5 + 1) / 2, (-0.25 + 1) / 2},
             "+Y: sc = x = 0.5, tc = z = -0.25");
  expectCube(ex03, {0.5f, -1, -0.25f}, CubeFace::NegativeY, {(0.5 + 1) / 2, (0.25 + 1) / 2},
             "-Y: sc = x = 0.5, tc = -z = 0.25");
  expectCube(ex03, {0.5f, -0.25f, 1}, CubeFace::PositiveZ, {(0.5 + 1) / 2, (0.25 + 1) / 2},
             "+Z: sc = x = 0.5, tc = -y = 0.25");
  expectCube(ex03, {0.5f, -0.25f, -1}, CubeFace::NegativeZ, {(-0.5 + 1) / 2, (0.25 + 1) / 2},
             "-Z: sc = -x = -0.5, tc = -y = 0.25");
  expectCube(ex03, {2, -1.5f, 0.5f}, CubeFace::PositiveX, {(-0.25 + 1) / 2, (0.75 + 1) / 2},
             "+X with ma = 2: sc / |ma| = -0.25, tc / |ma| = 0.75");
  expectCube(ex03, {0.3f, 0.2f, -4}, CubeFace::NegativeZ, {(-0.3 / 4 + 1) / 2, (-0.2 / 4 + 1) / 2},
             "-Z with |ma| = 4");
}

EX03_TEST(EX3_11_cubeMapFace, TiesPreferXThenY) {
  expectCube(ex03, {1, 1, 0.5f}, CubeFace::PositiveX, {(-0.5 + 1) / 2, 0}, "|x| = |y|: the x face");
  expectCube(ex03, {-1, 1, 0.5f}, CubeFace::NegativeX, {(0.5 + 1) / 2, 0}, "|x| = |y|, x < 0: -X");
  expectCube(ex03, {0.5f, 1, -1}, CubeFace::PositiveY, {(0.5 + 1) / 2, 0}, "|y| = |z|: the y face");
  expectCube(ex03, {0.2f, -1, 1}, CubeFace::NegativeY, {(0.2 + 1) / 2, 0}, "|y| = |z|, y < 0: -Y, tc = -z = -1");
  expectCube(ex03, {1, 0.5f, -1}, CubeFace::PositiveX, {1, (-0.5 + 1) / 2}, "|x| = |z|: the x face");
  expectCube(ex03, {-1, 1, 1}, CubeFace::NegativeX, {1, 0}, "|x| = |y| = |z|: the x face, -X");
  expectCube(ex03, {1, -1, -1}, CubeFace::PositiveX, {1, 1}, "|x| = |y| = |z|: the x face, +X");
}

EX03_TEST(EX3_11_cubeMapFace, NonUnitDirectionGivesTheSame) {
  const Vec3 directions[] = {{1, 0.5f, -0.25f}, {-0.3f, 0.9f, 0.1f}, {0.2f, -0.1f, -0.7f}, {0.6f, -0.6f, 0.1f}};
  for (const Vec3& d : directions)
    for (float scale : {1.0f / glm::length(d), 0.001f, 3.7f, 1000.0f, 1e-20f, 1e20f}) {
      const auto [face, st] = cubeModel(d);
      expectCube(ex03, d * scale, face, st, "the direction " + str(d) + " scaled by " + str(scale) +
                                                ": st = (sc / |ma| + 1) / 2 does not depend on the length");
    }
}

EX03_TEST(EX3_11_cubeMapFace, RandomMatchesTable) {
  for (int n = 0; n < 2000; ++n) {
    const Vec3 d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    const float big = std::max({ax, ay, az});
    if (big < 1e-3f) continue;
    const auto [face, st] = cubeModel(d);
    expectCube(ex03, d, face, st, "GL's table: the major axis, then sc, tc, ma");
  }
}

}  // namespace
}  // namespace shadelab::texture_test

// EX2.3 phongSpecular and EX2.4 blinnSpecular: the specular factors, their gates and pow(0, 0) = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <string>

#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

std::string specularCall(const char* name, const Vec3& n, const Vec3& l, const Vec3& v, float s) {
  return std::string(name) + "(n = " + str(n) + ", l = " + str(l) + ", v = " + str(v) +
         ", shininess = " + str(s) + ")";
}

void expectPhong(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s,
                 const std::string& why, bool exact_zero = false) {
  const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
  expectFactor(ex02.phongSpecular(n, l, v, s), specValue(b, s), specTolerance(b, s), exact_zero,
               specularCall("phongSpecular", n, l, v, s), why);
}

void expectBlinn(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s,
                 const std::string& why, bool exact_zero = false) {
  const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
  expectFactor(ex02.blinnSpecular(n, l, v, s), specValue(b, s), specTolerance(b, s), exact_zero,
               specularCall("blinnSpecular", n, l, v, s), why);
}

// The same, for a value this test states by hand: the independent rule must
// agree. A stated 0 must be exactly 0.
void expectPhongIs(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s, double value,
                   const std::string& why) {
  const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
  ASSERT_NEAR(specValue(b, s), value, 1e-6 + 1e-6 * value) << "test error: " << why;
  expectPhong(ex02, n, l, v, s, why, true);
}

void expectBlinnIs(const Ex02Table& ex02, const Vec3& n, const Vec3& l, const Vec3& v, float s, double value,
                   const std::string& why) {
  const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
  ASSERT_NEAR(specValue(b, s), value, 1e-6 + 1e-6 * value) << "test error: " << why;
  expectBlinn(ex02, n, l, v, s, why, true);
}

const float kShininesses[] = {0, 1, 2, 3, 7.5f, 10, 50, 100.25f, 128};

EX02_TEST(EX2_3_phongSpecular, HeadOn) {
  for (float s : kShininesses) expectPhongIs(ex02, kZ, kZ, kZ, s, 1, "n = l = v: r.v = 1, 1^s = 1");
}

EX02_TEST(EX2_3_phongSpecular, UsesTheReflectionVector) {
  // r = (-0.6, 0, 0.8), v = +z: r.v = 0.8 (Blinn's n.h would be 0.9487).
  expectPhongIs(ex02, kZ, {0.6f, 0, 0.8f}, kZ, 10, 0.1073741824, "r.v = 0.8, 0.8^10");
  expectPhongIs(ex02, kZ, {0.6f, 0, 0.8f}, {-0.6f, 0, 0.8f}, 10, 1, "v = r: r.v = 1");
}

EX02_TEST(EX2_3_phongSpecular, Shininess128) {
  // n = l = +z, so r = +z and r.v = v.z exactly.
  expectPhongIs(ex02, kZ, kZ, atCosine(0.99f), 128, 0.276252, "r.v = 0.99: 0.99^128 = 0.2763");
  expectPhongIs(ex02, kZ, kZ, atCosine(0.999f), 128, 0.879798, "r.v = 0.999: 0.999^128 = 0.8798");
  expectPhongIs(ex02, kZ, kZ, atCosine(0.5f), 128, std::pow(0.5, 128), "r.v = 0.5: 2^-128, a float denormal");
}

EX02_TEST(EX2_3_phongSpecular, ShininessZeroIsOneWhereverLit) {
  // pow(0, 0) counts as 1: with shininess 0 the factor is 1 whenever n.l > 0,
  // even where r.v <= 0 and max(r.v, 0) = 0.
  const Vec3 l{0.6f, 0, 0.8f};  // r = (-0.6, 0, 0.8)
  expectPhongIs(ex02, kZ, l, {0.6f, 0, -0.8f}, 0, 1, "n.l = 0.8, r.v = -1, shininess 0: 0^0 = 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 0, 1, "n.l = 1, r.v = 0 exactly, shininess 0: 0^0 = 1");
  expectPhongIs(ex02, kZ, l, {0, 0, 1}, 0, 1, "r.v = 0.8, shininess 0");
}

EX02_TEST(EX2_3_phongSpecular, ZeroWhenNlIsNotPositive) {
  // v = r throughout, so without the n.l <= 0 rule the factor would be 1.
  for (float s : {0.0f, 1.0f, 128.0f}) {
    expectPhongIs(ex02, kZ, {1, 0, 0}, {-1, 0, 0}, s, 0,
                  "n.l = 0 exactly (grazing), v = r: the n.l <= 0 rule gives 0");
    expectPhongIs(ex02, kZ, {1, 0, -1e-7f}, {-1, 0, -1e-7f}, s, 0, "n.l = -1e-7, v = r: 0");
    expectPhongIs(ex02, kZ, {0.8f, 0, -0.6f}, {-0.8f, 0, -0.6f}, s, 0, "n.l = -0.6 (light behind), v = r: 0");
    expectPhongIs(ex02, kZ, {0, 0, -1}, {0, 0, -1}, s, 0, "l = -n, v = r = -n: 0");
  }
  // n.l = +1e-7 is lit: r = (-1, 0, 1e-7), v = +z gives r.v = 1e-7.
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 0, 1, "n.l = +1e-7 is lit; shininess 0 gives 1");
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 1, double(1e-7f), "n.l = +1e-7, r.v = 1e-7, shininess 1");
  expectPhongIs(ex02, kZ, {1, 0, 1e-7f}, {-1, 0, 0}, 1, 1, "n.l = +1e-7, v = r");
}

EX02_TEST(EX2_3_phongSpecular, RvAtZeroAndTiny) {
  // n = l = +z: r = +z and r.v = v.z exactly.
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 1, 0, "r.v = 0 exactly, shininess 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 0}, 128, 0, "r.v = 0 exactly, shininess 128");
  expectPhongIs(ex02, kZ, kZ, {1, 0, 1e-7f}, 1, double(1e-7f), "r.v = +1e-7, shininess 1");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 1, 0, "r.v = -1e-7: max(r.v, 0) = 0");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 3, 0, "r.v = -1e-7, odd shininess 3: 0, not -1e-21");
  expectPhongIs(ex02, kZ, kZ, {1, 0, -1e-7f}, 0, 1, "r.v = -1e-7, shininess 0: 0^0 = 1");
}

EX02_TEST(EX2_3_phongSpecular, NegativeBaseNeverNaNOrNegative) {
  // r.v = -0.5 with n.l > 0: pow(-0.5, s) is negative for odd s and NaN for
  // fractional s; the base must be clamped first.
  for (float s : {1.0f, 3.0f, 5.0f, 127.0f, 0.5f, 2.5f, 100.25f})
    expectPhongIs(ex02, kZ, kZ, {0.8660254f, 0, -0.5f}, s, 0, "r.v = -0.5: max(r.v, 0)^s = 0");
}

EX02_TEST(EX2_3_phongSpecular, MatchesFormula) {
  int failures = 0;
  for (int i = 0; i < 1000 && failures < 10; ++i) {
    const Vec3 n = randomUnit(), l = randomUnit(), v = randomUnit();
    if (std::fabs(glm::dot(dbl(n), dbl(l))) < 1e-3) continue;  // away from the n.l gate
    const float s = kShininesses[i % std::size(kShininesses)];
    const SpecBase b = phongBase(dbl(n), dbl(l), dbl(v));
    const float got = ex02.phongSpecular(n, l, v, s);
    const bool ok = std::fabs(got - specValue(b, s)) <= specTolerance(b, s) && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << specularCall("phongSpecular", n, l, v, s) << " returned " << str(got) << ", expected "
                    << str(specValue(b, s)) << " (within " << str(specTolerance(b, s)) << ", never negative)";
  }
}

EX02_TEST(EX2_4_blinnSpecular, HeadOn) {
  for (float s : kShininesses) expectBlinnIs(ex02, kZ, kZ, kZ, s, 1, "n = l = v: h = n, 1^s = 1");
}

EX02_TEST(EX2_4_blinnSpecular, UsesTheHalfVector) {
  // h = normalize((0.6, 0, 1.8)): (n.h)^2 = 3.24 / 3.6 = 0.9, so (n.h)^10 = 0.9^5.
  expectBlinnIs(ex02, kZ, {0.6f, 0, 0.8f}, kZ, 10, 0.59049,
                "n.h = sqrt(0.9), not r.v = 0.8: 0.9^5 = 0.59049");
  expectBlinnIs(ex02, kZ, {0.6f, 0, 0.8f}, {-0.6f, 0, 0.8f}, 10, 1, "v = r: h = n");
}

EX02_TEST(EX2_4_blinnSpecular, Shininess128) {
  // l = v = +z: h = +z exactly, so n.h = n.z.
  expectBlinnIs(ex02, atCosine(0.99f), kZ, kZ, 128, 0.276252, "n.h = 0.99: 0.99^128 = 0.2763");
  expectBlinnIs(ex02, atCosine(0.999f), kZ, kZ, 128, 0.879798, "n.h = 0.999: 0.999^128 = 0.8798");
}

EX02_TEST(EX2_4_blinnSpecular, ShininessZeroIsOneWhereverLit) {
  // l = (0.8, 0, 0.6), v = -z: h = normalize((0.8, 0, -0.4)) has n.h < 0 while
  // n.l = 0.6 > 0. pow(0, 0) counts as 1, so shininess 0 gives 1; any other
  // shininess gives 0 (never negative, never NaN).
  const Vec3 l{0.8f, 0, 0.6f}, v{0, 0, -1};
  expectBlinnIs(ex02, kZ, l, v, 0, 1, "n.l = 0.6, n.h = -0.447, shininess 0: 0^0 = 1");
  for (float s : {1.0f, 3.0f, 127.0f, 0.5f, 2.5f, 128.0f})
    expectBlinnIs(ex02, kZ, l, v, s, 0, "n.l = 0.6, n.h = -0.447: max(n.h, 0)^s = 0, never negative or NaN");
}

EX02_TEST(EX2_4_blinnSpecular, NhExactlyZero) {
  // l + v = (1.2, 0, 0): h = +x, n.h = 0 exactly.
  const Vec3 l{0.6f, 0, 0.8f}, v{0.6f, 0, -0.8f};
  expectBlinnIs(ex02, kZ, l, v, 0, 1, "n.l = 0.8, n.h = 0, shininess 0: 0^0 = 1");
  expectBlinnIs(ex02, kZ, l, v, 1, 0, "n.h = 0, shininess 1");
  expectBlinnIs(ex02, kZ, l, v, 128, 0, "n.h = 0, shininess 128");
}

EX02_TEST(EX2_4_blinnSpecular, NhTiny) {
  // l + v = (1.2, 0, +-1.2e-7) (the z sum is exact): n.h = +-1e-7.
  const Vec3 l{0.6f, 0, 0.8f};
  const Vec3 above{0.6f, 0, -0.8f + 1e-7f}, below{0.6f, 0, -0.8f - 1e-7f};
  expectBlinn(ex02, kZ, l, above, 1, "n.h = +1e-7, shininess 1");
  expectBlinnIs(ex02, kZ, l, above, 0, 1, "n.h = +1e-7, shininess 0");
  expectBlinnIs(ex02, kZ, l, below, 1, 0, "n.h = -1e-7: max(n.h, 0) = 0");
  expectBlinnIs(ex02, kZ, l, below, 3, 0, "n.h = -1e-7, odd shininess 3: 0, not negative");
  expectBlinnIs(ex02, kZ, l, below, 0, 1, "n.h = -1e-7, shininess 0: 0^0 = 1");
}

EX02_TEST(EX2_4_blinnSpecular, HalfVectorUndefined) {
  // l + v = 0 exactly, with n.l > 0 (so v points into the surface, n.v < 0:
  // an odd input, but a legal one). The contract: take n.h = 0, so the factor
  // is 0^s: 1 for shininess 0, else 0. normalize(0) would give NaN.
  const Vec3 l{0.6f, 0, 0.8f};
  for (const Vec3& light : {l, kZ}) {
    expectBlinnIs(ex02, kZ, light, -light, 0, 1, "l + v = 0, n.l > 0, shininess 0: n.h taken as 0, 0^0 = 1");
    expectBlinnIs(ex02, kZ, light, -light, 1, 0, "l + v = 0, n.l > 0, shininess 1: n.h taken as 0");
    expectBlinnIs(ex02, kZ, light, -light, 128, 0, "l + v = 0, n.l > 0, shininess 128: n.h taken as 0");
  }
}

EX02_TEST(EX2_4_blinnSpecular, ZeroWhenNlIsNotPositive) {
  // v = +z throughout, so n.h > 0 and without the n.l <= 0 rule the factor would be positive.
  for (float s : {0.0f, 1.0f, 128.0f}) {
    expectBlinnIs(ex02, kZ, {1, 0, 0}, kZ, s, 0,
                  "n.l = 0 exactly (grazing), n.h = 0.707: the n.l <= 0 rule gives 0");
    expectBlinnIs(ex02, kZ, {1, 0, -1e-7f}, kZ, s, 0, "n.l = -1e-7, n.h = 0.707: 0");
    expectBlinnIs(ex02, kZ, {0.8660254f, 0, -0.5f}, kZ, s, 0, "n.l = -0.5 (light behind), n.h > 0: 0");
  }
  expectBlinnIs(ex02, kZ, {1, 0, 1e-7f}, kZ, 0, 1, "n.l = +1e-7 is lit; shininess 0 gives 1");
  expectBlinn(ex02, kZ, {1, 0, 1e-7f}, kZ, 1, "n.l = +1e-7 is lit: n.h = 0.7071");
  expectBlinn(ex02, kZ, {1, 0, 1e-7f}, kZ, 128, "n.l = +1e-7 is lit: (n.h)^128 = 2^-64");
}

EX02_TEST(EX2_4_blinnSpecular, MatchesFormula) {
  int failures = 0;
  for (int i = 0; i < 1000 && failures < 10; ++i) {
    const Vec3 n = randomUnit(), l = randomUnit(), v = randomUnit();
    if (std::fabs(glm::dot(dbl(n), dbl(l))) < 1e-3) continue;  // away from the n.l gate
    if (glm::length(dbl(l) + dbl(v)) < 1e-3) continue;         // and from l + v = 0
    const float s = kShininesses[i % std::size(kShininesses)];
    const SpecBase b = blinnBase(dbl(n), dbl(l), dbl(v));
    const float got = ex02.blinnSpecular(n, l, v, s);
    const bool ok = std::fabs(got - specValue(b, s)) <= specTolerance(b, s) && got >= 0.0f;
    if (!ok) ++failures;
    EXPECT_TRUE(ok) << specularCall("blinnSpecular", n, l, v, s) << " returned " << str(got) << ", expected "
                    << str(specValue(b, s)) << " (within " << str(specTolerance(b, s)) << ", never negative)";
  }
}

}  // namespace
}  // namespace shadelab::lighting_test

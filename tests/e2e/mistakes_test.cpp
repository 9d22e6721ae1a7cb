// A reference solution with one deliberate bug (a mistake("Name") test in a
// solution file, docs/mistakes.md) must fail the scenes that bug affects and
// pass every other one.
#include "cli_support.h"
#include "exercise_sources.h"
#include "shadelab/module/exercises.h"
#include "shadelab/scene.h"

#include <algorithm>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

using namespace e2e;

namespace {

struct Graded {
  std::set<std::string> failing, passing, failing_public;
  std::set<std::string> named;    // failing scenes whose report names this very mistake (alone or with look-alikes)
  std::set<std::string> unnamed;  // failing scenes whose report does not name it, with what it says instead
  std::set<std::string> terms_undeclared;  // failing scenes whose wrong terms the catalogue's "terms" leave out
  std::set<std::string> mislocalised;  // failing scenes whose "look at" is not a task the mistake's hint names
  std::map<std::string, shadelab::Scene> scenes;
  std::size_t not_calling = 0;  // scenes left out: they call none of the mistake's tasks, so they pass
};

// Every scene with the functions its reference recorded (`shadelab list`).
const nlohmann::json& listedScenes() {
  static const nlohmann::json scenes = [] {
    const CommandResult run = runShadelab("list --json --held-out");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output);
  }();
  return scenes;
}

// "02_lighting/spot_gl" for each refs/mistakes/spot_gl.<mistake>.png, public and held-out.
std::set<std::string> scenesWithStoredImage(const std::string& mistake) {
  std::set<std::string> ids;
  for (const char* side : {"exercises", "solutions"})
    for (const auto& exercise : fs::directory_iterator(fs::path(SHADELAB_SOURCE_ROOT) / side)) {
      const fs::path folder = exercise.path() / "refs" / "mistakes";
      if (!fs::is_directory(folder)) continue;
      const std::string suffix = "." + mistake + ".png";
      for (const auto& image : fs::directory_iterator(folder)) {
        const std::string name = image.path().filename().string();
        if (name.size() > suffix.size() && name.ends_with(suffix))
          ids.insert(exercise.path().filename().string() + "/" + name.substr(0, name.size() - suffix.size()));
      }
    }
  return ids;
}

Graded gradeMistake(const std::string& mistake) {
  // The tasks the mistake lies in: the tags its hint names, "(EX2.3)".
  const nlohmann::json entry = readJson(fs::path(SHADELAB_SOURCE_ROOT) / "solutions/mistakes.json")[mistake];
  const std::string hint = entry["hint"];
  const std::set<std::string> declared_terms(entry["terms"].begin(), entry["terms"].end());
  std::set<std::string> tasks;
  static const std::regex tag(R"(EX\d+\.\d+)");
  for (auto it = std::sregex_iterator(hint.begin(), hint.end(), tag); it != std::sregex_iterator(); ++it)
    tasks.insert(it->str());
  // The bug lies in the tasks its hint names, so only a scene that calls one of
  // them (the functions recorded with its reference) can show it: the others
  // run the very code the reference ran. Grading only those keeps the suite's
  // time to the scenes that matter; the scenes with a stored image of the
  // mistake must be among them, or the hint names the wrong task.
  std::string scenes;
  std::set<std::string> selected;
  for (const auto& scene : listedScenes())
    for (const auto& function : scene["functions"])
      if (tasks.count(function.get<std::string>().substr(0, function.get<std::string>().find(' '))))
        selected.insert(scene["id"].get<std::string>());
  for (const auto& id : selected) scenes += " --scenes '" + id + "'";
  for (const auto& id : scenesWithStoredImage(mistake))
    EXPECT_TRUE(selected.count(id)) << mistake << " has a stored image of " << id
                                    << ", which calls none of the tasks its hint names";
  const fs::path json = tempDir(mistake) / "grade.json";
  const CommandResult run = runShadelab("grade --held-out --unit-tests" + scenes + " --impl " +
                                        moduleFile("shadelab_mistake_" + mistake).string() + " --json " + json.string());
  Graded g;
  g.not_calling = listedScenes().size() - selected.size();
  EXPECT_EQ(run.exit_code, 1) << mistake << " must fail something:\n" << run.output;
  const nlohmann::json report = readJson(json);
  for (const auto& s : report["scenes"]) {
    const std::string id = s["id"];
    // A warning is a difference too: it counts as "affected", but only "fail" catches the mistake.
    EXPECT_TRUE(s["status"] == "pass" || s["status"] == "warn" || s["status"] == "fail")
        << id << ": " << s["status"] << " " << s["message"];
    g.scenes.emplace(id, shadelab::loadScene(s["file"].get<std::string>()));
    (s["status"] == "pass" ? g.passing : g.failing).insert(id);
    // Public or held-out is the scene's folder (exercises/ or solutions/), as the grader says.
    if (s["status"] == "fail" && s["visibility"] == "public") g.failing_public.insert(id);
    if (s["status"] == "fail") {
      // Named alone, or as one of look-alikes (each with the scene that tells them apart).
      bool named = false;
      if (s["mistake"].is_object()) {
        named = s["mistake"]["name"] == mistake;
        for (const auto& other : s["mistake"]["look_alikes"]) named = named || other["name"] == mistake;
      }
      if (named) g.named.insert(id);
      else g.unnamed.insert(id + " (it says " + s["mistake"].dump() + ")");
      for (const auto& t : s["terms"])
        if (t["rendered"] == true && t["matches"] == false && !declared_terms.count(t["term"]))
          g.terms_undeclared.insert(id + ": " + t["term"].get<std::string>());
    }
    // Substitution and the unit tests point at the task the mistake lies in.
    const std::string look_at = s["localisation"]["look_at"];
    if (s["status"] == "fail" && !tasks.count(look_at.substr(0, look_at.find(' '))))
      g.mislocalised.insert(id + " (look at \"" + look_at + "\": " + s["localisation"]["explanation"].get<std::string>() + ")");
  }
  return g;
}

// Every scene that differs must be one the bug can affect, and at least one
// public scene must fail, so a student sees the mistake without held-out scenes.
void expectFailsExactlyWhere(const std::string& mistake, const std::function<bool(const shadelab::Scene&)>& affected) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Graded g = gradeMistake(mistake);
  EXPECT_FALSE(g.failing_public.empty()) << mistake << " fails no public scene: no public scene catches it";
  EXPECT_TRUE(!g.passing.empty() || g.not_calling > 0) << mistake << " passes no scene";
  EXPECT_FALSE(g.named.empty()) << "the report names " << mistake << " on no scene it breaks (refs/mistakes/ images "
                                << "missing? run `shadelab refs update --only mistakes`)";
  for (const auto& id : g.failing)
    EXPECT_TRUE(affected(g.scenes.at(id))) << mistake << " fails " << id << ", which it should not affect";
  for (const auto& id : g.mislocalised) ADD_FAILURE() << mistake << " is localised elsewhere on " << id;
  // Consistent or silent must not mean silent about the catalogue's own bug.
  for (const auto& id : g.unnamed) ADD_FAILURE() << "the report does not name " << mistake << " on " << id;
  for (const auto& t : g.terms_undeclared)
    ADD_FAILURE() << mistake << " changes a term its \"terms\" in solutions/mistakes.json leave out, on " << t;
}

bool any(const shadelab::Scene& s, const std::function<bool(const shadelab::Object&)>& f) {
  return std::any_of(s.objects.begin(), s.objects.end(), f);
}
bool anyLight(const shadelab::Scene& s, const std::function<bool(const shadelab::Light&)>& f) {
  return std::any_of(s.lights.begin(), s.lights.end(), f);
}
bool nonZero(const shadelab::Color4& c) { return c.r != 0 || c.g != 0 || c.b != 0; }
bool positional(const shadelab::Light& l) { return l.position.w != 0; }
bool isSpot(const shadelab::Light& l) { return positional(l) && l.spot_cutoff != 180; }
bool attenuated(const shadelab::Light& l) {
  return positional(l) &&
         (l.constant_attenuation != 1 || l.linear_attenuation != 0 || l.quadratic_attenuation != 0 || isSpot(l));
}

bool shadesInCpp(const shadelab::Scene& s) { return s.lighting && s.pipeline != shadelab::Pipeline::Gl; }
bool hasSpecular(const shadelab::Scene& s) {
  return any(s, [](const auto& o) { return nonZero(o.material.specular); }) &&
         anyLight(s, [](const auto& l) { return nonZero(l.specular); });
}
bool uniform(const shadelab::Vec3& k) { return k.x == k.y && k.y == k.z; }

// The per-pixel pipeline samples the object's texture with the student's EX3.x functions.
bool samplesInCpp(const shadelab::Scene& s, const std::function<bool(const shadelab::SamplerState&)>& f) {
  return s.pipeline == shadelab::Pipeline::Phong && any(s, [&](const auto& o) { return o.texture && f(o.texture->sampler); });
}
// A cube-map background, sampled (linearly) by the student's EX3.x in the per-pixel pipeline.
bool cubeBackgroundInCpp(const shadelab::Scene& s) {
  return s.pipeline == shadelab::Pipeline::Phong && s.background_cube_map;
}
bool samplesLinearlyInCpp(const shadelab::Scene& s) {
  return cubeBackgroundInCpp(s) || samplesInCpp(s, [](const auto& t) {
           return t.mag == shadelab::Filter::Linear || t.min == shadelab::Filter::Linear;
         });
}

}  // namespace

TEST(Mistakes, NoNlGateFailsOnlyCppLitScenes) {
  expectFailsExactlyWhere("NoNlGate", shadesInCpp);
}

TEST(Mistakes, ReflectSignFlippedFailsOnlyPhongModelScenes) {
  expectFailsExactlyWhere("ReflectSignFlipped", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && s.specular_model == shadelab::ex02::SpecularModel::Phong;
  });
}

TEST(Mistakes, NormalMatrixNotInverseFailsOnlyNonUniformScales) {
  expectFailsExactlyWhere("NormalMatrixNotInverse", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && any(s, [](const auto& o) { return !uniform(o.transform.scale); });
  });
}

TEST(Mistakes, PhongBlinnSwappedFailsOnlyCppSpecularScenes) {
  expectFailsExactlyWhere("PhongBlinnSwapped", [](const shadelab::Scene& s) { return shadesInCpp(s) && hasSpecular(s); });
}

TEST(Mistakes, AttenuationOnEmissionFailsOnlyAttenuatedScenesWithASceneColor) {
  expectFailsExactlyWhere("AttenuationOnEmission", [](const shadelab::Scene& s) {
    const auto global = s.light_model.ambient;
    return shadesInCpp(s) && !s.lights.empty() && attenuated(s.lights.front()) && any(s, [&](const auto& o) {
             return nonZero(o.material.emission) || nonZero(o.material.ambient * global);
           });
  });
}

TEST(Mistakes, UnnormalizedHalfVectorFailsOnlyBlinnSpecularScenes) {
  expectFailsExactlyWhere("UnnormalizedHalfVector", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && s.specular_model == shadelab::ex02::SpecularModel::Blinn && hasSpecular(s) &&
           any(s, [](const auto& o) { return o.material.shininess != 0; });
  });
}

TEST(Mistakes, SpotCutoffDegreesAsRadiansFailsOnlyCppSpotScenes) {
  expectFailsExactlyWhere("SpotCutoffDegreesAsRadians",
                          [](const shadelab::Scene& s) { return shadesInCpp(s) && anyLight(s, isSpot); });
}

TEST(Mistakes, NormalizeNotEnabledFailsOnlyScaledGlLitScenes) {
  expectFailsExactlyWhere("NormalizeNotEnabled", [](const shadelab::Scene& s) {
    return s.lighting && s.pipeline == shadelab::Pipeline::Gl && any(s, [](const shadelab::Object& o) {
             const bool unit_normals = std::all_of(o.mesh.normals.begin(), o.mesh.normals.end(), [](const auto& n) {
               return std::abs(glm::length(n) - 1.0f) < 1e-3f;
             });
             return o.transform.scale != shadelab::Vec3(1) || !unit_normals;
           });
  });
}

TEST(Mistakes, WrongProvokingVertexFailsOnlyFlatTrianglesAndQuadsInCpp) {
  expectFailsExactlyWhere("WrongProvokingVertex", [](const shadelab::Scene& s) {
    return s.pipeline == shadelab::Pipeline::Phong && !s.lighting &&
           s.shade_model == shadelab::ex01::ShadeModel::Flat && any(s, [](const auto& o) {
             return !o.texture && o.mesh.primitive != shadelab::PrimitiveKind::Polygon;
           });
  });
}

// Points and lines drawn by the C++ track (phong) or by GL, and what they hold.
bool pointsOrLinesIn(const shadelab::Scene& s, shadelab::Pipeline pipeline,
                     const std::function<bool(const shadelab::Object&)>& has) {
  return s.pipeline == pipeline && any(s, has);
}
int roundedPointSize(float size) { return std::max(1, static_cast<int>(std::ceil(size - 0.5f))); }

TEST(Mistakes, PointEvenSizeCentredAsOddFailsOnlyCppScenesWithEvenPoints) {
  expectFailsExactlyWhere("PointEvenSizeCentredAsOdd", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [](const shadelab::Object& o) {
      const bool point_mode = o.polygon_mode == shadelab::ex01::PolygonMode::Point;
      return (o.point_size && roundedPointSize(*o.point_size) % 2 == 0) ||
             (point_mode && roundedPointSize(o.polygon_mode_size) % 2 == 0);
    });
  });
}

TEST(Mistakes, StippleBitsReversedFailsOnlyCppStippledScenes) {
  expectFailsExactlyWhere("StippleBitsReversed", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [](const shadelab::Object& o) { return o.lines && o.lines->stippled; });
  });
}

TEST(Mistakes, WideLineSpanAboveTheLineFailsOnlyCppScenesWithWideLines) {
  expectFailsExactlyWhere("WideLineSpanAboveTheLine", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [](const shadelab::Object& o) {
      return (o.lines && o.lines->width >= 1.5f) ||
             (o.polygon_mode == shadelab::ex01::PolygonMode::Line && o.polygon_mode_size >= 1.5f);
    });
  });
}

// Only where a solid line follows a stippled one does the stipple left on show.
TEST(Mistakes, StippleNeverDisabledFailsOnlyGlScenesWithASolidLineAfterAStippledOne) {
  expectFailsExactlyWhere("StippleNeverDisabled", [](const shadelab::Scene& s) {
    if (s.pipeline != shadelab::Pipeline::Gl) return false;
    bool stippled = false;
    for (const auto& o : s.objects) {
      if (o.lines && !o.lines->stippled && stippled) return true;
      if (o.lines && o.lines->stippled) stippled = true;
    }
    return false;
  });
}

TEST(Mistakes, PointSquareInclusiveEndFailsOnlyCppScenesWithPoints) {
  expectFailsExactlyWhere("PointSquareInclusiveEnd", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [](const shadelab::Object& o) {
      return o.point_size || o.polygon_mode == shadelab::ex01::PolygonMode::Point;
    });
  });
}

TEST(Mistakes, StippleBitNotShiftedFailsOnlyCppStippledScenes) {
  expectFailsExactlyWhere("StippleBitNotShifted", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [](const shadelab::Object& o) { return o.lines && o.lines->stippled; });
  });
}

TEST(Mistakes, WideLineEvenWidthCentredAsOddFailsOnlyCppScenesWithEvenWidths) {
  expectFailsExactlyWhere("WideLineEvenWidthCentredAsOdd", [](const shadelab::Scene& s) {
    const auto even = [](float width) { return width >= 1.5f && static_cast<int>(std::floor(width + 0.5f)) % 2 == 0; };
    return pointsOrLinesIn(s, shadelab::Pipeline::Phong, [&](const shadelab::Object& o) {
      return (o.lines && even(o.lines->width)) ||
             (o.polygon_mode == shadelab::ex01::PolygonMode::Line && even(o.polygon_mode_size));
    });
  });
}

TEST(Mistakes, PointsBeganAsLinesFailsOnlyGlScenesWithPoints) {
  expectFailsExactlyWhere("PointsBeganAsLines", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Gl, [](const shadelab::Object& o) { return o.point_size.has_value(); });
  });
}

TEST(Mistakes, LineWidthNotSetFailsOnlyGlScenesWithWideLines) {
  expectFailsExactlyWhere("LineWidthNotSet", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Gl, [](const shadelab::Object& o) { return o.lines && o.lines->width >= 1.5f; });
  });
}

TEST(Mistakes, PolygonModeLineAndPointSwappedFailsOnlyGlPolygonModeScenes) {
  expectFailsExactlyWhere("PolygonModeLineAndPointSwapped", [](const shadelab::Scene& s) {
    return pointsOrLinesIn(s, shadelab::Pipeline::Gl,
                           [](const shadelab::Object& o) { return o.polygon_mode != shadelab::ex01::PolygonMode::Fill; });
  });
}

TEST(Mistakes, FlippedVFailsOnlyCppTexturedScenes) {
  expectFailsExactlyWhere("FlippedV", [](const shadelab::Scene& s) {
    return samplesInCpp(s, [](const auto&) { return true; });
  });
}

TEST(Mistakes, NearestHalfTexelOffFailsOnlyCppNearestScenes) {
  expectFailsExactlyWhere("NearestHalfTexelOff", [](const shadelab::Scene& s) {
    return samplesInCpp(s, [](const auto& t) {
      return t.mag == shadelab::Filter::Nearest || t.min == shadelab::Filter::Nearest;
    });
  });
}

TEST(Mistakes, BilinearNoHalfTexelFailsOnlyCppLinearScenes) {
  expectFailsExactlyWhere("BilinearNoHalfTexel", samplesLinearlyInCpp);
}

TEST(Mistakes, RepeatWrongForNegativeFailsOnlyCppRepeatScenes) {
  expectFailsExactlyWhere("RepeatWrongForNegative", [](const shadelab::Scene& s) {
    return samplesInCpp(s, [](const auto& t) {
      return t.wrap_s == shadelab::WrapMode::Repeat || t.wrap_t == shadelab::WrapMode::Repeat;
    });
  });
}

TEST(Mistakes, FloatToUnorm8NoClampFailsOnlyByteColorsAboveOne) {
  expectFailsExactlyWhere("FloatToUnorm8NoClamp", [](const shadelab::Scene& s) {
    return any(s, [](const auto& o) {
      return o.draw == shadelab::GlDraw::ColoredMesh3ub &&
             std::any_of(o.mesh.colors.begin(), o.mesh.colors.end(),
                         [](const auto& c) { return c.r > 1 || c.g > 1 || c.b > 1; });
    });
  });
}

TEST(Mistakes, InterpolateWeightsRotatedFailsOnlyCppScenesWithVertexColors) {
  expectFailsExactlyWhere("InterpolateWeightsRotated", [](const shadelab::Scene& s) {
    return s.pipeline == shadelab::Pipeline::Phong && any(s, [](const auto& o) {
             return o.vertex_colors != shadelab::VertexColors::Uniform;
           });
  });
}

TEST(Mistakes, LambertNotClampedFailsOnlyCppLitScenes) { expectFailsExactlyWhere("LambertNotClamped", shadesInCpp); }

TEST(Mistakes, SpecularMissingFailsOnlyCppSpecularScenes) {
  expectFailsExactlyWhere("SpecularMissing", [](const shadelab::Scene& s) { return shadesInCpp(s) && hasSpecular(s); });
}

TEST(Mistakes, QuadraticAttenuationNotSquaredFailsOnlyCppQuadraticLights) {
  expectFailsExactlyWhere("QuadraticAttenuationNotSquared", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyLight(s, [](const auto& l) { return positional(l) && l.quadratic_attenuation != 0; });
  });
}

TEST(Mistakes, SpotExponentIgnoredFailsOnlyCppSpotsWithAnExponent) {
  expectFailsExactlyWhere("SpotExponentIgnored", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyLight(s, [](const auto& l) { return isSpot(l) && l.spot_exponent != 0; });
  });
}

TEST(Mistakes, FaceNormalReversedFailsOnlyLitFaceNormalScenes) {
  expectFailsExactlyWhere("FaceNormalReversed", [](const shadelab::Scene& s) {
    return s.lighting && any(s, [](const auto& o) { return o.normals == shadelab::NormalSource::Face; });
  });
}

TEST(Mistakes, NormalMatrixNotTransposedFailsOnlyNonUniformScales) {
  expectFailsExactlyWhere("NormalMatrixNotTransposed", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && any(s, [](const auto& o) { return !uniform(o.transform.scale); });
  });
}

TEST(Mistakes, BilinearWeightsSwappedFailsOnlyCppLinearScenes) {
  expectFailsExactlyWhere("BilinearWeightsSwapped", samplesLinearlyInCpp);
}

// Mipmaps are made by the student's halveTexture on both tracks (the GL track uploads them).
TEST(Mistakes, HalveTextureTakesOneTexelFailsOnlyMipmappedScenes) {
  expectFailsExactlyWhere("HalveTextureTakesOneTexel", [](const shadelab::Scene& s) {
    return any(s, [](const auto& o) { return o.texture && o.texture->mipmaps; });
  });
}

// The level of detail also decides magnification against minification, mipmaps or not.
TEST(Mistakes, LevelOfDetailWithoutLog2FailsOnlyCppTexturedScenes) {
  expectFailsExactlyWhere("LevelOfDetailWithoutLog2", [](const shadelab::Scene& s) {
    return cubeBackgroundInCpp(s) || samplesInCpp(s, [](const auto&) { return true; });
  });
}

TEST(Mistakes, NearestPowerOfTwoAlwaysUpFailsOnlyRescaledTextures) {
  expectFailsExactlyWhere("NearestPowerOfTwoAlwaysUp", [](const shadelab::Scene& s) {
    return any(s, [](const auto& o) { return o.texture && o.texture->rescale_to_power_of_two; });
  });
}

TEST(Mistakes, ModulateIgnoresFragmentFailsOnlyCppModulatedTextures) {
  expectFailsExactlyWhere("ModulateIgnoresFragment", [](const shadelab::Scene& s) {
    return s.pipeline == shadelab::Pipeline::Phong &&
           any(s, [](const auto& o) { return o.texture && o.texture->env == shadelab::EnvMode::Modulate; });
  });
}

namespace {
// The GL track's own calls: what Mesa draws from the student's glBegin/glEnd.
bool drawnByGl(const shadelab::Scene& s) { return s.pipeline == shadelab::Pipeline::Gl; }
bool unlitGl(const shadelab::Scene& s, shadelab::GlDraw draw) {
  return drawnByGl(s) && !s.lighting && any(s, [&](const auto& o) { return o.draw == draw && !o.texture; });
}
bool litByGl(const shadelab::Scene& s) { return drawnByGl(s) && s.lighting; }
bool texturedByGl(const shadelab::Scene& s) { return drawnByGl(s) && any(s, [](const auto& o) { return o.texture.has_value(); }); }
}  // namespace

// Fog computed by the student's EX4.1-EX4.3 (per pixel or per vertex), or set with glFog (EX4.4).
bool fogsInCpp(const shadelab::Scene& s) { return s.fog && s.pipeline != shadelab::Pipeline::Gl; }
bool fogsInCppWith(const shadelab::Scene& s, shadelab::ex04::FogMode mode) { return fogsInCpp(s) && s.fog->mode == mode; }

TEST(Mistakes, FogCoordinateRadialFailsOnlyCppFogScenes) { expectFailsExactlyWhere("FogCoordinateRadial", fogsInCpp); }
TEST(Mistakes, FogExp2NotSquaredFailsOnlyCppExp2Fog) {
  expectFailsExactlyWhere("FogExp2NotSquared",
                          [](const auto& s) { return fogsInCppWith(s, shadelab::ex04::FogMode::Exp2); });
}
TEST(Mistakes, FogFactorNotClampedFailsOnlyCppLinearFog) {
  // exp and exp2 stay within [0, 1] by themselves; only linear fog overshoots.
  expectFailsExactlyWhere("FogFactorNotClamped",
                          [](const auto& s) { return fogsInCppWith(s, shadelab::ex04::FogMode::Linear); });
}
TEST(Mistakes, FogBlendSwappedFailsOnlyCppFogScenes) { expectFailsExactlyWhere("FogBlendSwapped", fogsInCpp); }
TEST(Mistakes, FogModeNotSetFailsOnlyGlFogThatIsNotExp) {
  expectFailsExactlyWhere("FogModeNotSet", [](const auto& s) {
    return drawnByGl(s) && s.fog && s.fog->mode != shadelab::ex04::FogMode::Exp;
  });
}

TEST(Mistakes, ParallelogramVerticesCrossedFailsOnlyGlParallelograms) {
  expectFailsExactlyWhere("ParallelogramVerticesCrossed",
                          [](const auto& s) { return unlitGl(s, shadelab::GlDraw::Parallelogram); });
}
TEST(Mistakes, ColorAfterVertexFailsOnlyGlFloatColourMeshes) {
  expectFailsExactlyWhere("ColorAfterVertex", [](const auto& s) { return unlitGl(s, shadelab::GlDraw::ColoredMesh3f); });
}
TEST(Mistakes, ColorBytesNotScaledFailsOnlyGlByteColourMeshes) {
  expectFailsExactlyWhere("ColorBytesNotScaled", [](const auto& s) { return unlitGl(s, shadelab::GlDraw::ColoredMesh3ub); });
}
TEST(Mistakes, ShadeModelAlwaysSmoothFailsOnlyFlatGlScenes) {
  expectFailsExactlyWhere("ShadeModelAlwaysSmooth",
                          [](const auto& s) { return drawnByGl(s) && s.shade_model == shadelab::ex01::ShadeModel::Flat; });
}
TEST(Mistakes, SmoothNormalsOverwrittenFailsOnlyScenesWithSmoothNormals) {
  expectFailsExactlyWhere("SmoothNormalsOverwritten", [](const auto& s) {
    return s.lighting && any(s, [](const auto& o) { return o.normals == shadelab::NormalSource::Smooth; });
  });
}
TEST(Mistakes, TwoSideIgnoredFailsOnlyTwoSidedGlScenes) {
  expectFailsExactlyWhere("TwoSideIgnored", [](const auto& s) { return litByGl(s) && s.light_model.two_side; });
}
TEST(Mistakes, LightPositionWAlwaysOneFailsOnlyGlScenesWithADirectionalLight) {
  expectFailsExactlyWhere("LightPositionWAlwaysOne",
                          [](const auto& s) { return litByGl(s) && anyLight(s, [](const auto& l) { return !positional(l); }); });
}
TEST(Mistakes, ShininessNotSetFailsOnlySpecularGlScenes) {
  expectFailsExactlyWhere("ShininessNotSet", [](const auto& s) { return litByGl(s) && hasSpecular(s); });
}
TEST(Mistakes, NormalAfterVertexFailsOnlyLitGlScenes) { expectFailsExactlyWhere("NormalAfterVertex", litByGl); }
TEST(Mistakes, LatLongLongitudeReversedFailsOnlyLatLongScenes) {
  expectFailsExactlyWhere("LatLongLongitudeReversed",
                          [](const auto& s) { return any(s, [](const auto& o) { return o.texcoords_from == shadelab::TexcoordSource::LatLong; }); });
}
TEST(Mistakes, CubeFaceXSignsSwappedFailsOnlyCubeBackgroundsInCpp) {
  expectFailsExactlyWhere("CubeFaceXSignsSwapped", cubeBackgroundInCpp);
}
TEST(Mistakes, MinFilterNotSetFailsOnlyGlTexturedScenes) { expectFailsExactlyWhere("MinFilterNotSet", texturedByGl); }
TEST(Mistakes, EnvModeNotSetFailsOnlyGlTexturesThatDoNotModulate) {
  expectFailsExactlyWhere("EnvModeNotSet", [](const auto& s) {
    return texturedByGl(s) && any(s, [](const auto& o) { return o.texture && o.texture->env != shadelab::EnvMode::Modulate; });
  });
}
TEST(Mistakes, TexCoordAfterVertexFailsOnlyGlTexturedScenes) { expectFailsExactlyWhere("TexCoordAfterVertex", texturedByGl); }
TEST(Mistakes, CubeMapFacesInReverseFailsOnlyGlCubeBackgrounds) {
  expectFailsExactlyWhere("CubeMapFacesInReverse", [](const auto& s) { return drawnByGl(s) && s.background_cube_map; });
}

// The second mistake of a task: each task's classics, so that an independently
// written bug finds its own name (docs/mistakes.md).
TEST(Mistakes, ReflectWithoutFactorTwoFailsOnlyPhongModelScenes) {
  expectFailsExactlyWhere("ReflectWithoutFactorTwo", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && s.specular_model == shadelab::ex02::SpecularModel::Phong && hasSpecular(s);
  });
}
TEST(Mistakes, BlinnUsesLightNotHalfFailsOnlyBlinnSpecularScenes) {
  expectFailsExactlyWhere("BlinnUsesLightNotHalf", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && s.specular_model == shadelab::ex02::SpecularModel::Blinn && hasSpecular(s) &&
           any(s, [](const auto& o) { return o.material.shininess != 0; });
  });
}
TEST(Mistakes, AttenuationNotInvertedFailsOnlyCppAttenuatedLights) {
  expectFailsExactlyWhere("AttenuationNotInverted", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyLight(s, [](const auto& l) {
             return positional(l) && (l.constant_attenuation != 1 || l.linear_attenuation != 0 || l.quadratic_attenuation != 0);
           });
  });
}
TEST(Mistakes, SpotConeInvertedFailsOnlyCppSpotScenes) {
  expectFailsExactlyWhere("SpotConeInverted", [](const shadelab::Scene& s) { return shadesInCpp(s) && anyLight(s, isSpot); });
}
TEST(Mistakes, LightVectorReversedFailsOnlyCppPositionalLights) {
  expectFailsExactlyWhere("LightVectorReversed",
                          [](const shadelab::Scene& s) { return shadesInCpp(s) && anyLight(s, positional); });
}
TEST(Mistakes, LightAmbientMissingFailsOnlyCppLightsWithAnAmbient) {
  expectFailsExactlyWhere("LightAmbientMissing", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyLight(s, [](const auto& l) { return nonZero(l.ambient); }) &&
           any(s, [](const auto& o) { return nonZero(o.material.ambient); });
  });
}
TEST(Mistakes, MirroredRepeatStartsMirroredFailsOnlyCppMirroredTextures) {
  expectFailsExactlyWhere("MirroredRepeatStartsMirrored", [](const shadelab::Scene& s) {
    return samplesInCpp(s, [](const auto& t) {
      return t.wrap_s == shadelab::WrapMode::MirroredRepeat || t.wrap_t == shadelab::WrapMode::MirroredRepeat;
    });
  });
}
TEST(Mistakes, WrapModeNotSetFailsOnlyGlTexturesThatDoNotRepeat) {
  expectFailsExactlyWhere("WrapModeNotSet", [](const auto& s) {
    return texturedByGl(s) && any(s, [](const auto& o) {
             return o.texture && (o.texture->sampler.wrap_s != shadelab::WrapMode::Repeat ||
                                  o.texture->sampler.wrap_t != shadelab::WrapMode::Repeat);
           });
  });
}
TEST(Mistakes, FogLinearReversedFailsOnlyCppLinearFog) {
  expectFailsExactlyWhere("FogLinearReversed",
                          [](const auto& s) { return fogsInCppWith(s, shadelab::ex04::FogMode::Linear); });
}
TEST(Mistakes, FogCoordinateSignedFailsOnlyCppFogScenes) { expectFailsExactlyWhere("FogCoordinateSigned", fogsInCpp); }

TEST(Mistakes, LambertAbsoluteValueFailsOnlyCppLitScenes) { expectFailsExactlyWhere("LambertAbsoluteValue", shadesInCpp); }
TEST(Mistakes, SpecularMaterialNotSetFailsOnlySpecularGlScenes) {
  expectFailsExactlyWhere("SpecularMaterialNotSet", [](const auto& s) { return litByGl(s) && hasSpecular(s); });
}
TEST(Mistakes, LevelOfDetailMinInsteadOfMaxFailsOnlyCppTexturedScenes) {
  expectFailsExactlyWhere("LevelOfDetailMinInsteadOfMax", [](const shadelab::Scene& s) {
    return cubeBackgroundInCpp(s) || samplesInCpp(s, [](const auto&) { return true; });
  });
}
TEST(Mistakes, FogDensityNotSetFailsOnlyGlExpFogOfAnotherDensity) {
  expectFailsExactlyWhere("FogDensityNotSet", [](const auto& s) {
    return drawnByGl(s) && s.fog && s.fog->mode != shadelab::ex04::FogMode::Linear && s.fog->density != 1;
  });
}

TEST(Mistakes, LightingNotEnabledFailsOnlyLitGlScenes) { expectFailsExactlyWhere("LightingNotEnabled", litByGl); }
TEST(Mistakes, LocalViewerNotSetFailsOnlyGlLocalViewerSpecular) {
  expectFailsExactlyWhere("LocalViewerNotSet",
                          [](const auto& s) { return litByGl(s) && s.light_model.local_viewer && hasSpecular(s); });
}
TEST(Mistakes, SpotCutoffNotSetFailsOnlyGlSpotScenes) {
  expectFailsExactlyWhere("SpotCutoffNotSet", [](const auto& s) { return litByGl(s) && anyLight(s, isSpot); });
}
TEST(Mistakes, NearestPowerOfTwoAlwaysDownFailsOnlyRescaledTextures) {
  expectFailsExactlyWhere("NearestPowerOfTwoAlwaysDown", [](const shadelab::Scene& s) {
    return any(s, [](const auto& o) { return o.texture && o.texture->rescale_to_power_of_two; });
  });
}

// Colour material: each object's mode in a scene that uses it (None where an object gives none).
bool anyTracking(const shadelab::Scene& s, const std::function<bool(shadelab::ColorMaterialMode)>& f) {
  return s.lighting && any(s, [](const auto& o) { return o.color_material.has_value(); }) &&
         any(s, [&](const auto& o) { return f(o.color_material.value_or(shadelab::ColorMaterialMode::None)); });
}
TEST(Mistakes, AmbientAndDiffuseSetsDiffuseOnlyFailsOnlyCppAmbientAndDiffuseTracking) {
  expectFailsExactlyWhere("AmbientAndDiffuseSetsDiffuseOnly", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyTracking(s, [](auto m) { return m == shadelab::ColorMaterialMode::AmbientAndDiffuse; });
  });
}
TEST(Mistakes, ColorMaterialNoneTracksDiffuseFailsOnlyCppObjectsWithoutTracking) {
  expectFailsExactlyWhere("ColorMaterialNoneTracksDiffuse", [](const shadelab::Scene& s) {
    return shadesInCpp(s) && anyTracking(s, [](auto m) { return m == shadelab::ColorMaterialMode::None; });
  });
}
TEST(Mistakes, ColorMaterialNeverDisabledFailsOnlyGlObjectsAfterATrackingOne) {
  expectFailsExactlyWhere("ColorMaterialNeverDisabled", [](const shadelab::Scene& s) {
    bool tracked_before = false, then_none = false;
    for (const auto& o : s.objects) {
      const auto mode = o.color_material.value_or(shadelab::ColorMaterialMode::None);
      then_none = then_none || (tracked_before && mode == shadelab::ColorMaterialMode::None);
      tracked_before = tracked_before || mode != shadelab::ColorMaterialMode::None;
    }
    return litByGl(s) && then_none;
  });
}
TEST(Mistakes, ColorMaterialModeNotSetFailsOnlyGlTrackingOfAnotherMode) {
  expectFailsExactlyWhere("ColorMaterialModeNotSet", [](const shadelab::Scene& s) {
    return litByGl(s) && anyTracking(s, [](auto m) {
             return m != shadelab::ColorMaterialMode::None && m != shadelab::ColorMaterialMode::AmbientAndDiffuse;
           });
  });
}

// Unpacking: textures handed over as client rows ("upload"), and whether their rows carry padding.
int stride(int row_bytes, int alignment) { return (row_bytes + alignment - 1) / alignment * alignment; }
bool anyUpload(const shadelab::Scene& s, const std::function<bool(int row_bytes, int alignment)>& f) {
  return any(s, [&](const auto& o) {
    return o.texture && o.texture->upload &&
           f(o.texture->image.width * o.texture->upload->components, o.texture->upload->alignment);
  });
}
bool paddedRows(int row_bytes, int alignment) { return stride(row_bytes, alignment) != row_bytes; }
bool unpacksInCpp(const shadelab::Scene& s) { return s.pipeline != shadelab::Pipeline::Gl; }
TEST(Mistakes, RowStrideIgnoresAlignmentFailsOnlyCppPaddedRows) {
  expectFailsExactlyWhere("RowStrideIgnoresAlignment", [](const auto& s) { return unpacksInCpp(s) && anyUpload(s, paddedRows); });
}
TEST(Mistakes, RowStrideRoundsDownFailsOnlyCppPaddedRows) {
  expectFailsExactlyWhere("RowStrideRoundsDown", [](const auto& s) { return unpacksInCpp(s) && anyUpload(s, paddedRows); });
}
TEST(Mistakes, UnpackStrideIgnoredFailsOnlyCppPaddedRows) {
  expectFailsExactlyWhere("UnpackStrideIgnored", [](const auto& s) { return unpacksInCpp(s) && anyUpload(s, paddedRows); });
}
TEST(Mistakes, UnpackReadsBgrFailsOnlyCppUploads) {
  expectFailsExactlyWhere("UnpackReadsBgr", [](const auto& s) {
    return unpacksInCpp(s) && anyUpload(s, [](int, int) { return true; });
  });
}
TEST(Mistakes, UnpackAlignmentNotSetFailsOnlyGlRowsNotFourAligned) {
  expectFailsExactlyWhere("UnpackAlignmentNotSet", [](const auto& s) {
    return drawnByGl(s) && anyUpload(s, [](int row, int a) { return stride(row, a) != stride(row, 4); });
  });
}
TEST(Mistakes, UnpackAlignmentAlwaysOneFailsOnlyGlPaddedRows) {
  expectFailsExactlyWhere("UnpackAlignmentAlwaysOne", [](const auto& s) { return drawnByGl(s) && anyUpload(s, paddedRows); });
}

TEST(Mistakes, LitMeshNormalNotSetFailsOnlyGlLitMeshes) {
  expectFailsExactlyWhere("LitMeshNormalNotSet", [](const shadelab::Scene& s) {
    // GL's default normal is (0, 0, 1): an object whose normals all are that loses nothing.
    return litByGl(s) && !shadelab::usesColorMaterial(s) && any(s, [](const auto& o) {
             return !o.texture && std::any_of(o.mesh.normals.begin(), o.mesh.normals.end(),
                                              [](const auto& n) { return n != shadelab::Vec3(0, 0, 1); });
           });
  });
}
TEST(Mistakes, NearestIndexCastFailsOnlyCppNearestSamplingBelowZero) {
  expectFailsExactlyWhere("NearestIndexCast", [](const shadelab::Scene& s) {
    const bool below_zero = any(s, [](const auto& o) {
      return o.texture && (o.texcoords_from == shadelab::TexcoordSource::LatLong || std::any_of(o.mesh.texcoords.begin(), o.mesh.texcoords.end(),
                                                           [](const auto& st) { return st.x < 0 || st.y < 0; }));
    });
    return below_zero && samplesInCpp(s, [](const auto& t) {
             return t.mag == shadelab::Filter::Nearest || t.min == shadelab::Filter::Nearest;
           });
  });
}
TEST(Mistakes, TextureNotEnabledFailsOnlyGlTexturesTheStudentSetsUp) {
  expectFailsExactlyWhere("TextureNotEnabled", [](const shadelab::Scene& s) {
    return drawnByGl(s) && any(s, [](const auto& o) { return o.texture && !o.texture->upload; });
  });
}
TEST(Mistakes, MeshAlwaysTrianglesFailsOnlyGlFloatMeshesOfQuadsOrPolygons) {
  expectFailsExactlyWhere("MeshAlwaysTriangles", [](const shadelab::Scene& s) {
    return unlitGl(s, shadelab::GlDraw::ColoredMesh3f) &&
           any(s, [](const auto& o) { return o.mesh.primitive != shadelab::PrimitiveKind::Triangles; });
  });
}

bool generates(const shadelab::Scene& s, shadelab::TexGenMode mode) {
  return any(s, [&](const auto& o) { return texGen(o) == mode; });
}
bool generatesAny(const shadelab::Scene& s) {
  return generates(s, shadelab::TexGenMode::SphereMap) || generates(s, shadelab::TexGenMode::ReflectionMap);
}
TEST(Mistakes, ReflectionVectorSignFlippedFailsOnlyCppTexGen) {
  expectFailsExactlyWhere("ReflectionVectorSignFlipped", [](const auto& s) { return !drawnByGl(s) && generatesAny(s); });
}
// A cube map looks up a direction, whatever its length; only the vertices'
// different lengths change the interpolated one, so reflection maps may fail too.
TEST(Mistakes, ReflectionEyeNotNormalizedFailsOnlyCppTexGen) {
  expectFailsExactlyWhere("ReflectionEyeNotNormalized", [](const auto& s) { return !drawnByGl(s) && generatesAny(s); });
}
TEST(Mistakes, SphereMapWithoutPlusOneFailsOnlyCppSphereMaps) {
  expectFailsExactlyWhere("SphereMapWithoutPlusOne",
                          [](const auto& s) { return !drawnByGl(s) && generates(s, shadelab::TexGenMode::SphereMap); });
}
TEST(Mistakes, SphereMapNoHalfOffsetFailsOnlyCppSphereMaps) {
  expectFailsExactlyWhere("SphereMapNoHalfOffset",
                          [](const auto& s) { return !drawnByGl(s) && generates(s, shadelab::TexGenMode::SphereMap); });
}
TEST(Mistakes, TexGenOnlySFailsOnlyGlTexGen) {
  expectFailsExactlyWhere("TexGenOnlyS", [](const auto& s) { return drawnByGl(s) && generatesAny(s); });
}
TEST(Mistakes, ReflectionMapWithoutRFailsOnlyGlReflectionMaps) {
  expectFailsExactlyWhere("ReflectionMapWithoutR",
                          [](const auto& s) { return drawnByGl(s) && generates(s, shadelab::TexGenMode::ReflectionMap); });
}
// Generation left on shows only on a textured object drawn after a generated one.
TEST(Mistakes, TexGenNeverDisabledFailsOnlyGlTexturesAfterTexGen) {
  expectFailsExactlyWhere("TexGenNeverDisabled", [](const shadelab::Scene& s) {
    bool generated_before = false;
    for (const auto& o : s.objects) {
      if (generated_before && o.texture && texGen(o) == shadelab::TexGenMode::None) return drawnByGl(s);
      generated_before = generated_before || texGen(o) != shadelab::TexGenMode::None;
    }
    return false;
  });
}

// The names the solution files test with mistake("Name"), each once.
std::set<std::string> mistakesInSolutions() {
  std::set<std::string> names;
  const std::regex call(R"re(mistake\("(\w*)"\))re");
  for (const std::string& file : exerciseSources()) {
    std::ifstream in(fs::path(SHADELAB_SOURCE_ROOT) / "solutions" / file);
    const std::string text(std::istreambuf_iterator<char>(in), {});
    for (std::sregex_iterator it(text.begin(), text.end(), call), end; it != end; ++it) names.insert((*it)[1].str());
  }
  return names;
}

// One list: the names the solutions test, the catalogue the grader reads
// (solutions/mistakes.json, from which CMake builds the modules), the built
// modules and the tests above name the same mistakes. A misspelt name in a
// solution would build a module without the bug; this catches it.
TEST(Mistakes, CatalogueSolutionsModulesAndTestsAgree) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const std::set<std::string> in_solutions = mistakesInSolutions();
  std::ifstream in(fs::path(SHADELAB_SOURCE_ROOT) / "solutions" / "mistakes.json");
  ASSERT_TRUE(in) << "solutions/mistakes.json is missing";
  const auto catalogue = nlohmann::ordered_json::parse(in);
  ASSERT_TRUE(catalogue.is_object());
  std::vector<std::string> in_json;
  const std::regex tag(R"(EX[0-9]+\.[0-9]+)");
  for (const auto& [name, entry] : catalogue.items()) {
    in_json.push_back(name);
    for (const char* field : {"summary", "hint"}) {
      ASSERT_TRUE(entry.contains(field) && entry[field].is_string()) << name << " has no \"" << field << "\" string";
      EXPECT_FALSE(entry[field].get<std::string>().empty()) << name << "." << field << " is empty";
    }
    EXPECT_TRUE(std::regex_search(entry["hint"].get<std::string>(), tag)) << name << "'s hint names no task tag (EXn.m)";
    EXPECT_TRUE(fs::exists(moduleFile("shadelab_mistake_" + name))) << name << ": no module built";
  }
  EXPECT_EQ(in_solutions, std::set<std::string>(in_json.begin(), in_json.end()))
      << "the solutions' mistake(\"Name\") tests and mistakes.json name different mistakes";
  EXPECT_GE(in_json.size(), 78u);

  const std::set<std::string> names(in_json.begin(), in_json.end());
  for (const auto& file : fs::directory_iterator(fs::path(SHADELAB_BUILD_DIR) / "modules")) {
    const std::string stem = file.path().stem().string(), prefix = "shadelab_mistake_";
    if (stem.rfind(prefix, 0) == 0 && file.path().extension() == ".so") {
      EXPECT_TRUE(names.count(stem.substr(prefix.size()))) << file.path() << " is a module of no catalogued mistake";
    }
  }
  std::set<std::string> tested;
  const auto* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
  for (int i = 0; i < suite->total_test_count(); ++i) {
    const std::string test = suite->GetTestInfo(i)->name();
    for (const auto& name : names)
      if (test.rfind(name + "Fails", 0) == 0) tested.insert(name);
  }
  for (const auto& name : names) EXPECT_TRUE(tested.count(name)) << name << " has no Mistakes." << name << "Fails... test";
}

// docs/mistakes.md's look-alikes table is what the stored images say today:
// every pair `refs lookalikes` finds, with the scene that tells them apart.
TEST(Mistakes, DocsListEveryLookAlikePair) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const CommandResult run = runShadelab("refs lookalikes");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(fs::path(SHADELAB_SOURCE_ROOT) / "docs" / "mistakes.md");
  const std::string docs(std::istreambuf_iterator<char>(in), {});
  std::istringstream rows(run.output);
  int pairs = 0;
  for (std::string row; std::getline(rows, row);) {
    if (!row.starts_with("| `")) continue;
    ++pairs;
    EXPECT_NE(docs.find(row), std::string::npos)
        << "docs/mistakes.md lacks this look-alike row (paste the output of `shadelab refs lookalikes`):\n" << row;
  }
  EXPECT_GT(pairs, 0) << "no look-alikes at all? " << run.output;
}

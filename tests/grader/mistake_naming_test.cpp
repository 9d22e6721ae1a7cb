// Naming a known mistake, consistent or silent (shadelab/grader/mistake_naming.h,
// docs/mistakes.md "Naming a mistake"), on stored mistake images written here:
// a mistake is named only where the whole run agrees with it, look-alikes are
// named together with the scene that tells them apart.
#include "shadelab/grader/compare.h"
#include "shadelab/grader/mistake_naming.h"
#include "shadelab/grader/mistakes.h"

#include <gtest/gtest.h>

#include <unistd.h>

using namespace shadelab;
using namespace shadelab::grader;
namespace fs = std::filesystem;

namespace {

// 16x16, grey `level` with a 4x4 square of `square` in the corner `corner` (0-3).
Image picture(float level, float square = -1, int corner = 0) {
  Image image(16, 16, {level, level, level, 1});
  if (square >= 0)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        float* p = image.at(x + (corner % 2) * 12, y + (corner / 2) * 12);
        p[0] = p[1] = p[2] = square;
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

// A run of scenes "ex/s<k>" under a temporary refs folder, each with its
// reference, the mistakes' images, and the student's render.
class NamingRun {
 public:
  NamingRun() : root_(fs::temp_directory_path() / ("naming-" + std::to_string(getpid()) + "-" + std::to_string(counter_++))) {
    fs::create_directories(root_ / "refs" / "mistakes");
  }
  ~NamingRun() { fs::remove_all(root_); }

  SceneEntry entry(const std::string& name, Visibility v = Visibility::Public) const {
    return {root_ / (name + ".json"), root_ / "refs" / (name + ".png"), "ex", name, v};
  }
  // A stored mistake image: the mistake fails this scene.
  void mistake(const std::string& scene, const KnownMistake& m, const Image& image) const {
    writeImage(mistakeReference(entry(scene), m.name), image, PixelDepth::UInt8, mistakeMetadata(m, "ex/" + scene));
  }
  // A graded scene: the reference and the student's render.
  SceneGrade& scene(const std::string& name, const Image& reference, const Image& actual) {
    writeImage(entry(name).reference, reference);
    SceneGrade g;
    g.entry = entry(name);
    g.tolerance = exact();
    g.comparison = compareImages(actual, reference, g.tolerance);
    g.status = g.comparison.passed ? Status::Pass : Status::Fail;
    grades.push_back(g);
    actual_.push_back(actual);
    return grades.back();
  }
  void name(const std::vector<SceneEntry>& extra = {}) {
    std::vector<SceneEntry> stored = extra;
    for (std::size_t i = 0; i < grades.size(); ++i) {
      stored.push_back(grades[i].entry);
      if (grades[i].status == Status::Fail)
        grades[i].mistake_candidates =
            mistakeCandidates(actual_[i], grades[i].comparison, grades[i].entry, grades[i].tolerance, {});
    }
    nameMistakes(grades, stored, false);
  }
  std::vector<SceneGrade> grades;

 private:
  static inline int counter_ = 0;
  fs::path root_;
  std::vector<Image> actual_;
};

const KnownMistake kDark{"DarkSquare", "A dark square.", "Look at (EX9.1).", std::vector<std::string>{"specular"}};
const KnownMistake kAlsoDark{"AlsoDark", "Another dark square.", "Look at (EX9.2).", std::vector<std::string>{"diffuse"}};

}  // namespace

TEST(MistakeNaming, AMistakeTheCodeShowsOnEveryScenesItFailsIsNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s2", kDark, picture(0.25f, 0.0f));
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  run.scene("s2", picture(0.25f), picture(0.25f, 0.0f));
  run.name();
  for (const auto& g : run.grades) {
    ASSERT_TRUE(g.mistake) << g.entry.id();
    EXPECT_EQ(g.mistake->mistake.name, "DarkSquare");
    EXPECT_TRUE(g.mistake->look_alikes.empty());
    EXPECT_EQ(g.mistake->mistake.terms, kDark.terms) << "the stamp carries the terms";
  }
}

TEST(MistakeNaming, AMistakeThatWouldFailASceneTheCodePassesIsNotNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s2", kDark, picture(0.25f, 0.0f));
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));  // the same image as the mistake's here
  run.scene("s2", picture(0.25f), picture(0.25f));      // but this scene passes: it is not that bug
  run.name();
  EXPECT_FALSE(run.grades[0].mistake) << describeMistake(*run.grades[0].mistake);
}

TEST(MistakeNaming, AMistakeThatFailsASceneDifferentlyIsNotNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s2", kDark, picture(0.25f, 0.0f, 0));
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  run.scene("s2", picture(0.25f), picture(0.25f, 1.0f, 3));  // fails, but not the way the mistake does
  run.name();
  EXPECT_FALSE(run.grades[0].mistake);
  EXPECT_FALSE(run.grades[1].mistake);
}

TEST(MistakeNaming, AVariantNearerTheMistakeThanTheReferenceIsNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  // A bug that renders a little differently: the square not quite black.
  run.scene("s1", picture(0.5f), picture(0.5f, 0.08f));
  run.name();
  ASSERT_TRUE(run.grades[0].mistake);
  EXPECT_EQ(run.grades[0].mistake->mistake.name, "DarkSquare");
}

TEST(MistakeNaming, TermsTheMistakeCannotChangeSilenceIt) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  SceneGrade& g = run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  TermCheck diffuse;
  diffuse.term = Term::Diffuse;
  diffuse.rendered = true;
  diffuse.matches = false;
  g.terms.push_back(diffuse);  // the breakdown says diffuse; DarkSquare changes specular only
  run.name();
  EXPECT_FALSE(run.grades[0].mistake);
}

TEST(MistakeNaming, LookAlikesAreNamedTogetherWithTheSceneThatTellsThemApart) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s1", kAlsoDark, picture(0.5f, 0.0f));
  run.mistake("s9", kAlsoDark, picture(0.75f, 0.0f));  // a scene this run did not grade
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  run.name({run.entry("s9")});
  ASSERT_TRUE(run.grades[0].mistake);
  const MistakeMatch& m = *run.grades[0].mistake;
  ASSERT_EQ(m.look_alikes.size(), 1u) << describeMistake(m);
  EXPECT_NE(m.mistake.name, m.look_alikes[0].mistake.name);
  EXPECT_EQ(m.look_alikes[0].separating_scene, "ex/s9");
  EXPECT_NE(describeMistake(m).find("ex/s9 tells these two apart"), std::string::npos) << describeMistake(m);
}

TEST(MistakeNaming, OfTwoLookAlikesTheOneThatExplainsMoreScenesIsNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s1", kAlsoDark, picture(0.5f, 0.0f));
  run.mistake("s2", kDark, picture(0.25f, 0.0f));  // only DarkSquare explains s2 too
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  run.scene("s2", picture(0.25f), picture(0.25f, 0.0f));
  run.name();
  ASSERT_TRUE(run.grades[0].mistake);
  EXPECT_EQ(run.grades[0].mistake->mistake.name, "DarkSquare");
  EXPECT_TRUE(run.grades[0].mistake->look_alikes.empty()) << describeMistake(*run.grades[0].mistake);
}

TEST(MistakeNaming, OfTwoLookAlikesTheOneCloseOnMoreScenesIsNamed) {
  NamingRun run;
  run.mistake("s1", kDark, picture(0.5f, 0.0f));
  run.mistake("s1", kAlsoDark, picture(0.5f, 0.0f));
  run.mistake("s2", kDark, picture(0.25f, 0.0f));
  run.mistake("s2", kAlsoDark, picture(0.25f, 0.08f));  // both fail s2, AlsoDark a little differently
  run.scene("s1", picture(0.5f), picture(0.5f, 0.0f));
  run.scene("s2", picture(0.25f), picture(0.25f, 0.0f));  // DarkSquare's image exactly, AlsoDark's only nearly
  run.name();
  ASSERT_TRUE(run.grades[0].mistake);
  EXPECT_EQ(run.grades[0].mistake->mistake.name, "DarkSquare");
  EXPECT_TRUE(run.grades[0].mistake->look_alikes.empty()) << describeMistake(*run.grades[0].mistake);
}

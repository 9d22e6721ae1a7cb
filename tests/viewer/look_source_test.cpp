// The materials practical in the viewer: the tried material written into the
// student's lookMaterial (look_source.h) and the state's trial (viewer_state.h).
#include "look_source.h"
#include "viewer_state.h"

#include "shadelab/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

namespace shadelab::viewer {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = SHADELAB_SOURCE_ROOT;
const fs::path kSolutions = fs::path(SHADELAB_BUILD_DIR) / "modules/shadelab_solutions.so";

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Material tried() {
  Material m;
  m.ambient = {0.1f, 0.08f, 0.03f, 1};
  m.diffuse = {0.3f, 0.228f, 0.099f, 1};
  m.specular = {0.55f, 0.418f, 0.1815f, 1};
  m.shininess = 51.5f;
  return m;
}

TEST(LookSource, TheStubsBreakBecomesAReturnThatReadsBackTheSameFloats) {
  const std::string stub = readText(kRoot / "exercises/02_lighting/lighting.cpp");
  const std::string written = withLookWritten(stub, MaterialLook::Gold, tried());
  const std::string statement = lookReturnStatement(tried());
  EXPECT_NE(written.find("case MaterialLook::Gold: " + statement), std::string::npos) << written;
  EXPECT_NE(statement.find("{0.1f, 0.08f, 0.03f, 1.0f}"), std::string::npos) << statement;
  EXPECT_NE(statement.find("51.5f}"), std::string::npos) << statement;
  // Only that case changed; written again, the return is replaced, not added to.
  EXPECT_EQ(written.size() - stub.size(), statement.size() - std::string("break;").size());
  Material other = tried();
  other.shininess = 12;
  const std::string twice = withLookWritten(written, MaterialLook::Gold, other);
  EXPECT_NE(twice.find(lookReturnStatement(other)), std::string::npos);
  EXPECT_EQ(twice.find(statement), std::string::npos);
  EXPECT_NE(twice.find("case MaterialLook::Silver: break;"), std::string::npos) << "the other looks are untouched";
}

TEST(LookSource, CodeOfTheStudentsOwnIsLeftAloneWithTheLineToPaste) {
  const std::string own = "switch (look) {\n  case MaterialLook::Gold: {\n    Material m; return m;\n  }\n}\n";
  try {
    (void)withLookWritten(own, MaterialLook::Gold, tried());
    FAIL() << "a block of the student's own was rewritten";
  } catch (const LookSourceError& error) {
    EXPECT_NE(std::string(error.what()).find("replace it yourself with: " + lookReturnStatement(tried())),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW((void)withLookWritten("int x;\n", MaterialLook::Clay, tried()), LookSourceError);
}

TEST(LookSource, TheStateDrawsTheTrialAndWritesItIntoTheStudentsFile) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)";
  // A root of its own: the file written is a copy of the stub.
  const fs::path root = fs::temp_directory_path() / ("shadelab-look-" + std::to_string(::getpid()));
  fs::create_directories(root / "exercises/02_lighting");
  fs::copy_file(kRoot / "exercises/02_lighting/lighting.cpp", root / "exercises/02_lighting/lighting.cpp",
                fs::copy_options::overwrite_existing);
  ViewerOptions o;
  o.root = root;
  o.build_dir = SHADELAB_BUILD_DIR;
  o.scenes = {(kRoot / "exercises/02_lighting/scenes/look_gold_gl.json").string()};
  o.implementation = kSolutions.string();
  o.watch = false;
  ViewerState state(o);
  std::ostringstream errors;
  ASSERT_TRUE(state.findScenes(errors)) << errors.str();
  state.startStudentImplementation();
  state.render(false);
  ASSERT_EQ(state.shown().actual.looks.size(), 1u) << state.shown().actual.error;
  const Material solutions = state.shown().actual.looks[0].material;

  state.tryLook(0, tried());
  state.render(false);
  ASSERT_EQ(state.shown().actual.looks.size(), 1u);
  EXPECT_EQ(state.shown().actual.looks[0].material.shininess, tried().shininess) << "the trial is what is drawn";
  EXPECT_TRUE(state.slot().edited.objects[1].look_trial) << "the torus is gold too: one look, one material";
  EXPECT_NE(state.shown().actual.looks[0].material.shininess, solutions.shininess);

  state.writeLook(0);
  EXPECT_FALSE(state.messageIsError()) << state.message();
  EXPECT_NE(readText(root / "exercises/02_lighting/lighting.cpp")
                .find("case MaterialLook::Gold: " + lookReturnStatement(tried())),
            std::string::npos);
  EXPECT_FALSE(state.slot().edited.objects[0].look_trial) << "written: the file's material is drawn again";
  fs::remove_all(root);
}

}  // namespace
}  // namespace shadelab::viewer

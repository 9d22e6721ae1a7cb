// The viewer's state model and scripted mode without a window: choosing a
// scene, applying and resetting an edit, the comparison against the stored or
// the live reference, a module rebuild's result, a failed render, the scripted
// --then-set sequence, the status file.
#include "scene_edit.h"
#include "scripted.h"
#include "viewer_state.h"

#include "shadelab/scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace shadelab::viewer {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = SHADELAB_SOURCE_ROOT;
const fs::path kBuild = SHADELAB_BUILD_DIR;
const fs::path kSolutions = kBuild / "modules/shadelab_solutions.so";
const fs::path kStubs = kBuild / "modules/shadelab_exercises.so";
const std::string kScene = "02_lighting/lecture_example_phong";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

ViewerOptions optionsFor(std::vector<std::string> scenes, const fs::path& module) {
  ViewerOptions o;
  o.root = kRoot;
  o.build_dir = kBuild;
  o.scenes = std::move(scenes);
  o.implementation = module.string();  // a module path: loaded, never built
  o.watch = false;
  return o;
}

// A state with its scenes found and the student module (and the reference, if any) loaded.
std::unique_ptr<ViewerState> started(const ViewerOptions& o) {
  auto state = std::make_unique<ViewerState>(o);
  std::ostringstream errors;
  EXPECT_TRUE(state->findScenes(errors)) << errors.str();
  state->loadReferenceImplementation();
  state->startStudentImplementation();
  return state;
}

#define NEEDS_SOLUTIONS() \
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)"

TEST(ViewerStateScenes, IdsAndPatternsFindScenesAndAnUnknownNameSaysWhatToRun) {
  ViewerState one(optionsFor({kScene}, kStubs));
  std::ostringstream errors;
  ASSERT_TRUE(one.findScenes(errors));
  EXPECT_EQ(one.count(), 1u);
  EXPECT_EQ(one.slot().entry.id(), kScene);

  ViewerState pattern(optionsFor({"02_lighting/lecture_example_*"}, kStubs));
  ASSERT_TRUE(pattern.findScenes(errors));
  EXPECT_GT(pattern.count(), 1u);

  ViewerState unknown(optionsFor({"02_lighting/no_such_scene"}, kStubs));
  EXPECT_FALSE(unknown.findScenes(errors));
  EXPECT_TRUE(contains(errors.str(), "02_lighting/no_such_scene")) << errors.str();
  EXPECT_TRUE(contains(errors.str(), "shadelab list")) << errors.str();
}

TEST(ViewerStateScenes, ChoosingASceneWrapsAroundAndAsksForARender) {
  auto state = started(optionsFor({"02_lighting/lecture_example_*"}, kStubs));
  state->render(false);
  EXPECT_FALSE(state->pendingRender());
  EXPECT_EQ(state->current(), 0u);
  state->previousScene();
  EXPECT_EQ(state->current(), state->count() - 1);
  EXPECT_TRUE(state->pendingRender());
  state->render(false);
  state->nextScene();
  EXPECT_EQ(state->current(), 0u);
  EXPECT_EQ(state->status()["index"], 0);
  EXPECT_EQ(state->status()["scene"], state->slot().entry.id());
}

TEST(ViewerStateScenes, ABadSettingIsTheScenesErrorAndWhatTheWindowShows) {
  ViewerOptions o = optionsFor({kScene}, kStubs);
  o.settings = {"material.bogus=1"};
  auto state = started(o);
  EXPECT_FALSE(state->loadSlot(state->slot()));
  EXPECT_EQ(state->slot().load_error.rfind("--set", 0), 0u) << state->slot().load_error;
  state->render(false);
  EXPECT_EQ(state->shown().actual.error, state->slot().load_error);
  EXPECT_EQ(state->status()["scene_error"], state->slot().load_error);
}

TEST(ViewerStateRender, AStubThatThrowsNotImplementedIsAFailedRenderThatNamesIt) {
  if (!fs::exists(kStubs)) GTEST_SKIP() << "build shadelab_exercises first";
  auto state = started(optionsFor({kScene}, kStubs));
  ASSERT_TRUE(state->studentError().empty()) << state->studentError();
  state->render(false);
  const Rendered& a = state->shown().actual;
  EXPECT_FALSE(a.image.has_value());
  EXPECT_TRUE(contains(a.error, "not implemented")) << a.error;
  EXPECT_TRUE(contains(a.error, "EX")) << "the message names the function's tag: " << a.error;
  EXPECT_FALSE(state->shown().comparison.has_value());
  EXPECT_EQ(state->status()["render"]["ok"], false);
  EXPECT_EQ(state->status()["render"]["message"], a.error);
}

// One ladder (grader::renderCaught): the window's message for a failed render is
// the one `shadelab grade` reports. (The grader runs as a program: forking its
// workers from a process that has rendered already would hang in Mesa.)
TEST(ViewerStateRender, TheWindowSaysWhatTheGraderReportsAboutTheSameFailure) {
  if (!fs::exists(kStubs)) GTEST_SKIP() << "build shadelab_exercises first";
  auto state = started(optionsFor({kScene}, kStubs));
  state->render(false);
  ASSERT_FALSE(state->shown().actual.image);

  const fs::path json = fs::temp_directory_path() / ("shadelab-viewer-grade-" + std::to_string(getpid()) + ".json");
  const std::string command = (kBuild / "shadelab").string() + " grade --sandbox none --scenes " + kScene +
                              " --impl " + kStubs.string() + " --json " + json.string() + " > /dev/null 2>&1";
  ASSERT_NE(std::system(command.c_str()), -1);
  std::ifstream in(json);
  ASSERT_TRUE(in) << command;
  const auto report = nlohmann::json::parse(in);
  fs::remove(json);
  ASSERT_EQ(report["scenes"].size(), 1u);
  EXPECT_EQ(report["scenes"][0]["status"], "not implemented");
  EXPECT_EQ(state->shown().actual.error, report["scenes"][0]["message"]);
}

TEST(ViewerStateRender, AModuleThatDoesNotLoadIsTheRendersMessage) {
  auto state = started(optionsFor({kScene}, kBuild / "modules/no_such_module.so"));
  EXPECT_TRUE(contains(state->studentError(), "cannot load the module")) << state->studentError();
  state->render(false);
  EXPECT_EQ(state->shown().actual.error, state->studentError());
}

TEST(ViewerStateRender, AnUneditedSceneIsScoredAgainstItsStoredReference) {
  NEEDS_SOLUTIONS();
  auto state = started(optionsFor({kScene}, kSolutions));
  state->render(false);
  ASSERT_TRUE(state->shown().actual.image) << state->shown().actual.error;
  ASSERT_TRUE(state->shown().comparison);
  EXPECT_TRUE(state->shown().comparison->passed);
  EXPECT_TRUE(contains(state->shown().expected_source, "stored reference")) << state->shown().expected_source;
  EXPECT_FALSE(state->shown().actual.calls.empty()) << "the module records what the scene called";
  const auto status = state->status();
  EXPECT_EQ(status["comparison"]["passed"], true);
  EXPECT_EQ(status["edited"], false);
  EXPECT_EQ(status["pending_render"], false);
}

TEST(ViewerStateEdits, AnEditIsComparedWithTheLiveReferenceAndResetGoesBack) {
  NEEDS_SOLUTIONS();
  auto state = started(optionsFor({kScene}, kSolutions));
  state->render(false);
  ASSERT_TRUE(state->shown().expected);
  const Image stored = *state->shown().expected;

  state->beginFrame();
  state->applyScriptedEdit({"material.shininess=3"});
  EXPECT_TRUE(state->slot().modified());
  EXPECT_TRUE(state->pendingRender());
  EXPECT_EQ(state->status()["edited_frame"], state->frame());
  EXPECT_EQ(state->status()["frames_after_edit"], 0);
  state->render(false);
  ASSERT_TRUE(state->shown().actual.image) << state->shown().actual.error;
  EXPECT_EQ(state->shown().expected_source, "reference implementation, rendered live");
  ASSERT_TRUE(state->shown().comparison);
  EXPECT_TRUE(state->shown().comparison->passed) << "the solutions against themselves";
  const auto against_stored = grader::compareImages(*state->shown().actual.image, stored, state->slot().grading.tolerance);
  EXPECT_FALSE(against_stored.passed) << "shininess 3 moves the highlight away from the stored image";
  EXPECT_EQ(state->status()["shininess"][0], 3.0f);

  state->resetEdits();
  EXPECT_FALSE(state->slot().modified());
  state->render(false);
  EXPECT_TRUE(contains(state->shown().expected_source, "stored reference")) << state->shown().expected_source;
  EXPECT_TRUE(state->shown().comparison && state->shown().comparison->passed);
}

TEST(ViewerStateEdits, WhileTheCameraMovesTheReferenceWaitsUnlessItIsShown) {
  NEEDS_SOLUTIONS();
  auto state = started(optionsFor({kScene}, kSolutions));
  state->render(false);
  orbitCamera(state->slot().edited.camera, 10, 0);
  state->markCameraMoved();
  state->render(true);
  EXPECT_TRUE(state->shown().actual.image);
  EXPECT_TRUE(state->expectedPending()) << "the live reference waits for the drag to end";
  EXPECT_FALSE(state->shown().comparison);
  EXPECT_TRUE(state->pendingRender());

  state->cameraReleased();
  state->render(false);
  EXPECT_FALSE(state->expectedPending());
  ASSERT_TRUE(state->shown().comparison);
  EXPECT_EQ(state->shown().expected_source, "reference implementation, rendered live");

  state->setView(View::Reference);
  orbitCamera(state->slot().edited.camera, 10, 0);
  state->markCameraMoved();
  state->render(true);
  EXPECT_FALSE(state->expectedPending()) << "the reference view shows it, so it renders while moving";
}

TEST(ViewerStateEdits, SavingWritesASceneThatLoadsBackOrSaysWhyNot) {
  NEEDS_SOLUTIONS();
  auto state = started(optionsFor({kScene}, kSolutions));
  state->applyScriptedEdit({"material.shininess=7"});
  const fs::path dir = fs::temp_directory_path() / ("shadelab-viewer-state-" + std::to_string(getpid()));
  fs::create_directories(dir);
  state->saveEdited(dir / "saved.json");
  EXPECT_FALSE(state->messageIsError()) << state->message();
  EXPECT_TRUE(contains(state->message(), "saved ")) << state->message();
  EXPECT_EQ(loadScene(dir / "saved.json").objects[0].material.shininess, 7.0f);
  state->saveEdited(dir / "saved.json" / "inside_a_file.json");  // its folder is a file
  EXPECT_TRUE(state->messageIsError()) << state->message();
  EXPECT_TRUE(contains(state->message(), "inside_a_file.json")) << state->message();
  fs::remove_all(dir);
}

TEST(ViewerStateBuild, ABuildResultLoadsItsModuleOrSaysWhyNot) {
  if (!fs::exists(kStubs)) GTEST_SKIP() << "build shadelab_exercises first";
  auto state = started(optionsFor({kScene}, kBuild / "modules/no_such_module.so"));
  state->render(false);

  BuildResult failed;
  failed.ok = false;
  failed.output = "lighting.cpp:3:1: error: expected ';'";
  state->takeBuildResult(failed);
  EXPECT_TRUE(state->buildFailed());
  EXPECT_TRUE(state->pendingRender());
  EXPECT_EQ(state->status()["build"]["ok"], false);
  EXPECT_EQ(state->status()["build"]["output"], failed.output);

  BuildResult compiled;
  compiled.ok = true;
  compiled.module = kStubs;
  state->takeBuildResult(compiled);
  EXPECT_FALSE(state->buildFailed());
  EXPECT_TRUE(state->studentError().empty()) << state->studentError();
  state->render(false);
  EXPECT_TRUE(contains(state->shown().actual.error, "not implemented")) << "rendered with the new module: "
                                                                        << state->shown().actual.error;

  BuildResult unloadable;
  unloadable.ok = true;
  unloadable.module = kBuild / "modules/no_such_module.so";
  state->takeBuildResult(unloadable);
  EXPECT_TRUE(state->buildFailed()) << "a module that does not load is a failed build";
  EXPECT_TRUE(contains(state->lastBuild()->output, "cannot load the module")) << state->lastBuild()->output;
}

// A module linked with exercise 02 as stubs (its source did not compile): 02's
// scene shows the compiler's first error, as batch grading says it, and 01's
// scene renders with the module; the status says "partial".
TEST(ViewerStateBuild, AScenesUncompiledExerciseShowsItsCompileErrorTheOthersRender) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "needs the reference implementation (not in a student kit)";
  auto state = started(optionsFor({kScene, "01_color/quad_flat_math"}, kStubs));
  BuildResult partial;
  partial.ok = true;
  partial.module = kSolutions;
  partial.uncompiled.push_back({"02_lighting", "02_lighting/lighting.cpp",
                                "02_lighting/lighting.cpp:3:1: error: expected ';'"});
  state->takeBuildResult(partial);
  EXPECT_FALSE(state->buildFailed());
  ASSERT_NE(state->shownSceneUncompiled(), nullptr);
  EXPECT_TRUE(state->showBuildOutput());
  state->render(false);
  EXPECT_FALSE(state->shown().actual.image.has_value());
  EXPECT_EQ(state->shown().actual.error, "compile error: 02_lighting/lighting.cpp:3:1: error: expected ';'");
  const auto status = state->status();
  EXPECT_EQ(status["build"]["state"], "partial");
  EXPECT_EQ(status["build"]["uncompiled"][0]["source"], "02_lighting/lighting.cpp");

  state->nextScene();
  EXPECT_EQ(state->shownSceneUncompiled(), nullptr);
  EXPECT_FALSE(state->showBuildOutput()) << "the other exercise's scene is not covered";
  state->render(false);
  EXPECT_TRUE(state->shown().actual.image.has_value()) << state->shown().actual.error;

  state->previousScene();
  state->showReference(true);
  EXPECT_EQ(state->shownSceneUncompiled(), nullptr) << "the reference implementation compiled";
}

TEST(ViewerStateBuild, WithoutAModuleTheRenderSaysWhetherTheCodeCompiled) {
  ViewerState state(optionsFor({kScene}, kStubs));  // the module is never started
  std::ostringstream errors;
  ASSERT_TRUE(state.findScenes(errors));
  state.render(false);
  EXPECT_EQ(state.shown().actual.error, "no implementation module loaded");
  BuildResult failed;
  failed.ok = false;
  state.takeBuildResult(failed);
  state.render(false);
  EXPECT_EQ(state.shown().actual.error, "your code does not compile (see the build output)");
}

// ---- the scripted mode ----

TEST(ViewerScripted, ThenSetTakesTheScreenshotBeforeEditsAndShootsTheNextFrame) {
  ViewerOptions o = optionsFor({kScene}, kStubs);
  o.frames = 2;
  o.screenshot = "after.png";
  o.screenshot_before = "before.png";
  o.then_settings = {"material.shininess=5"};
  auto state = started(o);
  ScriptedRun script(o);
  EXPECT_TRUE(script.active());
  EXPECT_EQ(script.timeout(), 120);
  std::vector<std::string> shots;
  const auto shoot = [&](const fs::path& p) { shots.push_back(p.string()); };

  EXPECT_EQ(script.afterFrame(*state, false, shoot), ScriptedRun::Step::Continue);
  EXPECT_EQ(script.afterFrame(*state, true, shoot), ScriptedRun::Step::Continue);
  EXPECT_TRUE(shots.empty()) << "two settled frames are asked for";
  EXPECT_EQ(script.afterFrame(*state, true, shoot), ScriptedRun::Step::Continue);
  ASSERT_EQ(shots, std::vector<std::string>{"before.png"});
  EXPECT_TRUE(state->pendingRender());
  EXPECT_EQ(state->slot().edited.objects[0].material.shininess, 5.0f);
  EXPECT_EQ(script.afterFrame(*state, false, shoot), ScriptedRun::Step::Continue) << "not settled yet";
  EXPECT_EQ(script.afterFrame(*state, true, shoot), ScriptedRun::Step::Finished);
  EXPECT_EQ(shots, (std::vector<std::string>{"before.png", "after.png"}));
}

TEST(ViewerScripted, ARefusedThenSetIsABadEditAndAWindowIsNotScripted) {
  ViewerOptions o = optionsFor({kScene}, kStubs);
  o.frames = 1;
  o.then_settings = {"material.nope=1"};
  auto state = started(o);
  ScriptedRun script(o);
  EXPECT_EQ(script.afterFrame(*state, true, [](const fs::path&) {}), ScriptedRun::Step::BadEdit);

  ViewerOptions window = optionsFor({kScene}, kStubs);
  ScriptedRun interactive(window);
  EXPECT_FALSE(interactive.active());
  EXPECT_EQ(interactive.timeout(), 0);
  EXPECT_FALSE(interactive.pastTimeout());
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(interactive.afterFrame(*state, true, [](const fs::path&) { FAIL() << "no screenshot"; }),
              ScriptedRun::Step::Continue);
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ViewerScripted, TheStatusFileIsRewrittenOnlyWhenItChangesOrWhenForced) {
  const fs::path file = fs::temp_directory_path() / ("shadelab-viewer-status-" + std::to_string(getpid()) + ".json");
  StatusFile status(file);
  status.write({{"frame", 1}}, false);
  EXPECT_TRUE(contains(readText(file), "\"frame\": 1"));
  std::ofstream(file) << "scribbled";
  status.write({{"frame", 1}}, false);
  EXPECT_EQ(readText(file), "scribbled") << "unchanged status, no write";
  status.write({{"frame", 1}}, true);
  EXPECT_TRUE(contains(readText(file), "\"frame\": 1"));
  status.write({{"frame", 2}}, false);
  EXPECT_TRUE(contains(readText(file), "\"frame\": 2"));
  fs::remove(file);
}

TEST(ViewerScripted, FrameStatsGiveTheMedianAndNinetiethPercentileOfRenderingFrames) {
  auto state = started(optionsFor({kScene}, kStubs));
  for (double ms : {5.0, 1.0, 3.0, 2.0, 4.0}) state->timings().addFrame(ms, true);
  state->timings().addFrame(100, false);  // a frame without a render is not counted
  const auto stats = frameStats(*state);
  EXPECT_EQ(stats["frames_with_render_ms"].size(), 5u);
  EXPECT_EQ(stats["median_frame_ms"], 3.0);
  EXPECT_EQ(stats["p90_frame_ms"], 5.0);
  EXPECT_EQ(stats["scene"], kScene);
  EXPECT_NEAR(state->timings().averageFrameMs(), 115.0 / 6, 1e-9);
}

}  // namespace
}  // namespace shadelab::viewer

// End to end: the shadelab CLI as a student, an instructor and CI run it.
#include "cli_support.h"
#include "shadelab/image.h"

#include <algorithm>
#include <map>

using namespace e2e;


TEST(Cli, SolutionsPassEveryScene) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  const fs::path dir = tempDir("solutions");
  const CommandResult run = runShadelab("grade --impl solutions --held-out --report " + (dir / "report").string() +
                           " --json " + (dir / "grade.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = readJson(dir / "grade.json");
  ASSERT_FALSE(report["scenes"].empty());
  for (const auto& scene : report["scenes"]) {
    EXPECT_EQ(scene["status"], "pass") << scene["id"] << ": " << scene["message"];
    EXPECT_EQ(scene["points"], scene["max_points"]) << scene["id"];
    EXPECT_GT(scene["render_ms"].get<double>(), 0) << scene["id"] << ": render time is reported";
    EXPECT_FALSE(scene["renderer"]["renderer"].get<std::string>().empty()) << scene["id"];
    EXPECT_EQ(scene["numeric"]["nan"], 0) << scene["id"] << ": the solutions never produce NaN";
    EXPECT_EQ(scene["numeric"]["negative"], 0) << scene["id"] << ": nor values below -0.5/255";
  }
  EXPECT_TRUE(fs::exists(dir / "report/results.json"));
  EXPECT_TRUE(fs::exists(dir / "report/01_color/parallelogram.actual.png"));
}

TEST(Cli, StubsAreNotImplementedAndDoNotCrash) {
  const fs::path dir = tempDir("stubs");
  const CommandResult run = runShadelab("grade --impl exercises --json " + (dir / "grade.json").string());
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const auto report = readJson(dir / "grade.json");
  ASSERT_FALSE(report["scenes"].empty());
  for (const auto& scene : report["scenes"]) {
    EXPECT_EQ(scene["status"], "not implemented") << scene["id"] << ": " << scene["message"];
    EXPECT_EQ(scene["points"], 0) << scene["id"];
    EXPECT_NE(scene["message"].get<std::string>().find("EX"), std::string::npos)
        << scene["id"] << ": the message names the task tag: " << scene["message"];
  }
}

TEST(Cli, RefsCheckAgreesWithSolutions) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  // The term and mistake images are checked by their own ctest cases (refs.check_*).
  const CommandResult run = runShadelab("refs check --only references");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("references agree"), std::string::npos) << run.output;
}

TEST(Cli, RefsCheckFailsWhenAReferenceIsWrong) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  // A private copy of one exercise whose reference belongs to another scene.
  const fs::path root = tempDir("refs-wrong");
  const fs::path src = fs::path(SHADELAB_SOURCE_ROOT) / "exercises/01_color";
  fs::create_directories(root / "exercises/01_color/scenes");
  fs::create_directories(root / "exercises/01_color/refs");
  fs::copy_file(src / "scenes/parallelogram.json", root / "exercises/01_color/scenes/parallelogram.json");
  fs::copy_file(src / "refs/parallelogram_sky.png", root / "exercises/01_color/refs/parallelogram.png");
  const CommandResult run = runShadelab("refs check --root " + root.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("FAIL"), std::string::npos) << run.output;
}

// Every scene has the solutions' render time (refs/timings.json); a tree
// without one fails the check, and `refs update --only timings` makes it.
TEST(Cli, RefsTimingsAreMadeByTheirCommandAndCheckedForEveryScene) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  const fs::path root = tempDir("refs-timings");
  const fs::path src = fs::path(SHADELAB_SOURCE_ROOT) / "exercises/01_color";
  fs::create_directories(root / "exercises/01_color/scenes");
  fs::create_directories(root / "exercises/01_color/refs");
  for (const char* name : {"parallelogram", "triangle_smooth_3f"})
    fs::copy_file(src / "scenes" / (std::string(name) + ".json"), root / "exercises/01_color/scenes" / (std::string(name) + ".json"));
  const CommandResult missing = runShadelab("refs check --only timings --root " + root.string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("01_color/parallelogram [timing]: FAIL: " + (root / "exercises/01_color/refs/timings.json").string() +
                                " has no render time for it (run `shadelab refs update --only timings`)"),
            std::string::npos) << missing.output;
  const CommandResult update = runShadelab("refs update --only timings --root " + root.string());
  ASSERT_EQ(update.exit_code, 0) << update.output;
  const nlohmann::json timings = readJson(root / "exercises/01_color/refs/timings.json");
  EXPECT_EQ(timings["rounds"], 5);
  EXPECT_NE(timings["machine"].get<std::string>().find("cores"), std::string::npos) << timings["machine"];
  for (const char* name : {"parallelogram", "triangle_smooth_3f"}) {
    const auto& t = timings["scenes"][name];
    EXPECT_GT(t["min_ms"].get<double>(), 0) << name;
    EXPECT_LE(t["min_ms"].get<double>(), t["median_ms"].get<double>()) << name;
    EXPECT_LE(t["median_ms"].get<double>(), t["max_ms"].get<double>()) << name;
  }
  const CommandResult check = runShadelab("refs check --only timings --root " + root.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  // A malformed file is located; grading goes on without the reference's times.
  std::ofstream(root / "exercises/01_color/refs/timings.json") << "{\"scenes\": {\"parallelogram\": {\"median_ms\": -1}}}";
  const CommandResult bad = runShadelab("refs check --only timings --root " + root.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("timings.json:1:"), std::string::npos) << bad.output;
}

TEST(Cli, RenderWritesTheImage) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ in this tree (student kit)";
  const fs::path out = tempDir("render") / "p.png";
  const CommandResult run = runShadelab("render 01_color/parallelogram --impl solutions -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(run.output.find("llvmpipe"), std::string::npos) << "the renderer is named: " << run.output;
}

TEST(Cli, ListShowsScenesAndTheFunctionsTheyNeed) {
  const CommandResult run = runShadelab("list --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto list = nlohmann::json::parse(run.output);
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& s : list) by_id[s["id"]] = s;
  ASSERT_TRUE(by_id.count("01_color/parallelogram")) << run.output;
  EXPECT_EQ(by_id["01_color/parallelogram"]["functions"], nlohmann::json({"EX1.1 drawParallelogram"}));
  EXPECT_EQ(by_id["01_color/quad_flat_math"]["functions"], nlohmann::json({"EX1.7 provokingVertex"}));
  for (const auto& [id, s] : by_id) EXPECT_EQ(s["visibility"], "public") << id << ": held-out scenes stay hidden";
}

// Each scene says what it tests; what it tests it calls (the reference's
// recorded calls), and "also calls" is the rest of them.
TEST(Cli, ListSplitsWhatEachSceneTestsFromWhatItAlsoCalls) {
  const CommandResult run = runShadelab("list --json --held-out");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto list = nlohmann::json::parse(run.output);
  int with_also_calls = 0;
  for (const auto& s : list) {
    const auto& calls = s["functions"];
    ASSERT_FALSE(s["tests"].empty()) << s["id"];
    for (const auto& t : s["tests"])
      EXPECT_NE(std::find(calls.begin(), calls.end(), t), calls.end())
          << s["id"] << " says it tests " << t << ", but its reference never calls it: " << calls;
    EXPECT_EQ(s["tests"].size() + s["also_calls"].size(), calls.size()) << s["id"];
    // An exercise builds on the earlier ones only (the mistake tests rely on it).
    for (const auto& c : calls)
      EXPECT_LE(std::stoi(c.get<std::string>().substr(2)), std::stoi(s["exercise"].get<std::string>()))
          << s["id"] << " calls " << c << ", a later exercise's function";
    with_also_calls += !s["also_calls"].empty();
  }
  EXPECT_GT(with_also_calls, 10) << "lit scenes also call shade()'s helpers";
  const CommandResult text = runShadelab("list --held-out");
  EXPECT_NE(text.output.find("02_lighting/nonuniform_scale_gouraud"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("    tests: EX2.10 normalMatrix\n    also calls: EX2.2 lambert;"), std::string::npos)
      << text.output;
}

TEST(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(runShadelab("").exit_code, 2);
  EXPECT_EQ(runShadelab("grade --no-such-flag").exit_code, 2);
  EXPECT_EQ(runShadelab("grade --scenes 'no_such_scene_*'").exit_code, 2);
  EXPECT_EQ(runShadelab("render no_such_scene -o /tmp/x.png").exit_code, 2);
}

// A malformed scene file: exit 2, and the message gives file:line:column and what to fix.
struct BadScene {
  const char* name;
  const char* text;
  int line;
  const char* hint;
};

class MalformedScene : public testing::TestWithParam<BadScene> {};

TEST_P(MalformedScene, ExitsWith2AndSaysWhereAndWhat) {
  const BadScene& bad = GetParam();
  const fs::path file = tempDir(bad.name) / "scenes" / (std::string(bad.name) + ".json");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << bad.text;
  const CommandResult run = runShadelab("render " + file.string() + " -o /tmp/never-written.png");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  const std::string where = file.string() + ":" + std::to_string(bad.line) + ":";
  EXPECT_NE(run.output.find(where), std::string::npos) << "expected " << where << " in: " << run.output;
  EXPECT_NE(run.output.find(bad.hint), std::string::npos) << "expected '" << bad.hint << "' in: " << run.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, MalformedScene,
    testing::Values(
        BadScene{"bad_json", "{\n  \"pipeline\": \"gl\",\n  \"size\": [256, 256\n}\n", 4, "error"},
        BadScene{"unknown_light_kind", "{\n  \"lights\": [\n    {\"kind\": \"laser\", \"position\": [0, 0, 1, 0]}\n  ]\n}\n", 3,
                 "directional"},
        BadScene{"shininess_200", "{\n  \"objects\": [{\n    \"mesh\": {\"kind\": \"sphere\"},\n    \"material\": {\"shininess\": 200}\n  }]\n}\n",
                 4, "[0, 128]"}),
    [](const testing::TestParamInfo<BadScene>& p) { return std::string(p.param.name); });

TEST(Cli, HostileImplementationCostsOnlyItsOwnScenes) {
  const fs::path dir = tempDir("hostile");
  const fs::path module = fs::path(SHADELAB_BUILD_DIR) / "modules/hostile_color.so";
  const CommandResult run = runShadelab("grade --impl " + module.string() + " --timeout 3 --json " + (dir / "grade.json").string());
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const auto report = readJson(dir / "grade.json");
  std::map<std::string, std::string> status;
  for (const auto& s : report["scenes"]) status[s["name"]] = s["status"];
  EXPECT_EQ(status["parallelogram"], "crash") << "segfault in drawParallelogram";
  EXPECT_EQ(status["triangle_smooth_3f"], "timeout") << "endless loop in drawColoredMesh3f";
  EXPECT_EQ(status["triangle_smooth_3ub"], "crash") << "abort() in drawColoredMesh3ub";
  EXPECT_EQ(status["triangle_flat_3f"], "error") << "exit(0) in setShadeModel";
  EXPECT_EQ(status["quad_flat_math"], "error") << "provokingVertex returned 7";
  EXPECT_EQ(status["triangle_smooth_math"], "fail") << "NaN colors";
  for (const auto& s : report["scenes"])
    if (s["name"] == "triangle_smooth_math") {
      EXPECT_GT(s["numeric"]["nan"].get<long>(), 1000) << "the NaNs are counted, not clamped away: " << s["numeric"];
      EXPECT_GE(s["numeric"]["first_pixel"][0].get<int>(), 0) << "and located";
      EXPECT_TRUE(s["mistake"].is_null()) << "NaN everywhere is no known mistake; the report must not guess: "
                                          << s["mistake"];
    }
  EXPECT_EQ(report["points"], 0);
}

TEST(Cli, CompareGivesTheVerdictAndExitCode) {
  const fs::path refs = fs::path(SHADELAB_SOURCE_ROOT) / "exercises/01_color/refs";
  const std::string same = (refs / "parallelogram.png").string();
  const std::string other = (refs / "parallelogram_sky.png").string();
  const fs::path json = tempDir("compare") / "compare.json";
  CommandResult run = runShadelab("compare " + same + " " + same + " --scene 01_color/parallelogram --json " + json.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("pass"), std::string::npos) << run.output;
  EXPECT_EQ(readJson(json)["points"], 2) << "the scene's points";
  run = runShadelab("compare " + other + " " + same);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("fail"), std::string::npos) << run.output;
  EXPECT_EQ(runShadelab("compare /no/such.png " + same).exit_code, 2);
}

// The issue's three cases through the command line: a blank image, a constant
// image of the reference's mean colour and a one-pixel shift of the reference.
TEST(Cli, CompareScoresBlankAndConstantZeroAndAOnePixelShiftFull) {
  const std::string scene = "02_lighting/lecture_example_phong";
  const fs::path reference_file = fs::path(SHADELAB_SOURCE_ROOT) / "exercises/02_lighting/refs/lecture_example_phong.png";
  const shadelab::Image expected = shadelab::readImage(reference_file);
  const fs::path dir = tempDir("compare-cases");

  double mean[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < expected.pixels.size(); ++i) mean[i % 4] += expected.pixels[i];
  const double n = double(expected.width) * expected.height;
  shadelab::Image shifted = expected;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 1; x < expected.width; ++x) shifted.set(x, y, expected.color(x - 1, y));

  const std::map<std::string, shadelab::Image> cases = {
      {"blank", shadelab::Image(expected.width, expected.height, {0, 0, 0, 1})},
      {"constant", shadelab::Image(expected.width, expected.height,
                                   {float(mean[0] / n), float(mean[1] / n), float(mean[2] / n), float(mean[3] / n)})},
      {"shifted", shifted}};
  for (const auto& [name, image] : cases) {
    const fs::path file = dir / (name + ".png"), json = dir / (name + ".json");
    shadelab::writeImage(file, image);
    const CommandResult run =
        runShadelab("compare " + file.string() + " " + reference_file.string() + " --scene " + scene + " --json " + json.string());
    const nlohmann::json result = readJson(json);
    if (name == "shifted") {
      EXPECT_EQ(run.exit_code, 0) << run.output;
      EXPECT_EQ(result["points"], result["max_points"]) << name << ": " << run.output;
    } else {
      EXPECT_EQ(run.exit_code, 1) << run.output;
      EXPECT_EQ(result["points"], 0) << name << ": " << run.output;
    }
  }
}

// One point per task's unit-test group: the solutions earn all, the stubs none
// (each group "not implemented"), and a function that crashes or hangs the
// test program loses only its own group.
TEST(Cli, UnitTestGroupsAreScoredPerTask) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("unit-groups");
  const auto groups = [&](const std::string& impl) {
    const fs::path json = dir / (fs::path(impl).stem().string() + ".json");
    runShadelab("grade --unit-tests --scenes 01_color/parallelogram --timeout 5 --impl " + impl + " --json " + json.string());
    return readJson(json)["unit_tests"];
  };
  const nlohmann::json solutions = groups("solutions");
  ASSERT_GE(solutions.size(), 25u) << "every task with unit tests has a group (GL-track tasks are graded by scenes)";
  for (const auto& g : solutions) {
    EXPECT_EQ(g["status"], "pass") << g;
    EXPECT_EQ(g["points"], g["max_points"]) << g;
  }
  const nlohmann::json stubs = groups("exercises");
  ASSERT_EQ(stubs.size(), solutions.size());
  for (const auto& g : stubs) {
    EXPECT_EQ(g["points"], 0) << g;
    EXPECT_EQ(g["status"], "not implemented") << g;
  }
  // hostile_units: floatToUnorm8 segfaults, unorm8ToFloat never returns.
  const nlohmann::json hostile = groups((fs::path(SHADELAB_BUILD_DIR) / "modules/hostile_units.so").string());
  std::map<std::string, std::string> status;
  for (const auto& g : hostile) status[g["group"]] = g["status"];
  EXPECT_EQ(status["EX1.5 floatToUnorm8"], "crash") << hostile.dump(1);
  EXPECT_EQ(status["EX1.6 unorm8ToFloat"], "timeout") << hostile.dump(1);
  EXPECT_EQ(status["EX1.7 provokingVertex"], "pass") << "the other groups of the same program still count";
  EXPECT_EQ(status["EX1.8 interpolateSmooth"], "pass");
  EXPECT_EQ(status["EX2.1 reflect"], "not implemented");
}

// As root the grader renders each scene as an unprivileged user: a module in a
// folder only root may enter (mktemp -d makes 0700 ones) must still be graded.
TEST(Cli, ModuleInAPrivateFolderIsGraded) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  char private_dir[] = "/tmp/shadelab-e2e-private-XXXXXX";
  ASSERT_NE(mkdtemp(private_dir), nullptr);
  const fs::path module = fs::path(private_dir) / "mine.so";
  fs::copy_file(moduleFile("shadelab_solutions"), module);
  for (const char* sandbox : {"none", "auto"}) {
    const CommandResult run =
        runShadelab(std::string("grade --sandbox ") + sandbox + " --scenes 01_color/parallelogram --impl " + module.string());
    EXPECT_EQ(run.exit_code, 0) << sandbox << ":\n" << run.output;
  }
  fs::remove_all(private_dir);
}

// Ill-posed scenes are found, not shipped (docs/grading.md, "Envelopes"): a
// light exactly in the plane it lights, with a specular material, switches the
// whole highlight on or off on a rounding, and `refs update` flags it.
TEST(Cli, RefsUpdateFlagsAnIllPosedScene) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path root = tempDir("ill-posed");
  fs::create_directories(root / "exercises/02_lighting/scenes");
  const auto write = [&](const std::string& name, const std::string& light_z) {
    std::ofstream(root / "exercises/02_lighting/scenes" / (name + ".json"))
        << R"({"pipeline": "phong", "size": [64, 64],
  "camera": {"projection": "perspective", "fovy": 40, "eye": [0, -2, 2.5], "target": [0, 0, 0]},
  "objects": [{"mesh": {"kind": "plane", "nx": 8, "ny": 8},
               "material": {"diffuse": [0.5, 0.5, 0.5], "specular": [1, 1, 1], "shininess": 0}}],
  "lights": [{"kind": "point", "position": [0.3, 0.2, )" << light_z << R"(, 1]}],
  "grading": {"tests": ["EX2.7 shade"]}})";
  };
  write("light_in_plane_phong", "0");        // n.l = 0: the gate n.l > 0 flips on any rounding
  write("light_above_plane_phong", "0.5");  // well-posed: no pixel near the gate
  const CommandResult run = runShadelab("refs update --root " + root.string() + " --only references --only envelopes");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("flagged (over 1% stiff): light_in_plane_phong\n"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(root / "exercises/02_lighting/refs/envelopes/light_in_plane_phong.png")) << run.output;
  fs::remove_all(root);
}

// One engine renders a submission's scenes in turn (docs/isolation.md): the
// order must not matter. The same module graded in two shuffled orders by one
// engine (--jobs 1) and in the usual order by two gives the same record for
// every scene, everything but the render times.
TEST(Cli, ScenesGradeTheSameInAnyOrder) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path dir = tempDir("shuffled");
  const auto graded = [&](const std::string& name, const std::string& flags) {
    const fs::path json = dir / (name + ".json");
    const CommandResult run = runShadelab("grade --no-localise --impl " + moduleFile("variant_lighting").string() +
                                          " " + flags + " --json " + json.string());
    std::map<std::string, nlohmann::json> scenes;
    if (!fs::exists(json)) {
      ADD_FAILURE() << name << ": " << run.output.substr(0, 2000);
      return scenes;
    }
    const nlohmann::json report = readJson(json);
    for (auto s : report["scenes"]) {
      s.erase("render_ms");
      scenes[s["id"]] = s;
    }
    return scenes;
  };
  const auto usual = graded("usual", "--jobs 2");
  ASSERT_GT(usual.size(), 100u);
  for (const char* seed : {"1", "20261216"}) {
    const auto shuffled = graded(std::string("seed") + seed, std::string("--jobs 1 --shuffle ") + seed);
    ASSERT_EQ(shuffled.size(), usual.size());
    for (const auto& [id, record] : usual) EXPECT_EQ(shuffled.at(id), record) << "seed " << seed << ": " << id;
  }
}

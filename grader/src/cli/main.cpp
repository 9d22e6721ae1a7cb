// The shadelab command line: list, render, grade, compare, sweep, batch (and
// batch merge), kit, refs update|check; `view` starts the viewer.
// Exit codes: 0 success, 1 something did not pass, 2 bad input or usage.
#include "shadelab/huge_pages.h"
#include "shadelab/atomic_file.h"
#include "shadelab/grader/batch.h"
#include "shadelab/grader/catalogue.h"
#include "shadelab/grader/envelope.h"
#include "shadelab/grader/grade.h"
#include "shadelab/grader/gradescope_export.h"
#include "shadelab/grader/kit.h"
#include "shadelab/grader/lookalikes.h"
#include "shadelab/grader/refs.h"
#include "shadelab/grader/report.h"
#include "shadelab/grader/sweep.h"
#include "shadelab/grader/tolerance.h"
#include "shadelab/scene_names.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::grader;

namespace {

fs::path executableDir() { return fs::canonical("/proc/self/exe").parent_path(); }

struct Common {
  std::string root = SHADELAB_SOURCE_ROOT;
  std::string impl = "exercises";
  int jobs = std::max(1u, std::thread::hardware_concurrency());
  double timeout = 20;
  std::string sandbox = "auto";  // docs/isolation.md
  std::uint64_t shuffle = 0;

  WorkerOptions workers(const std::string& implementation) const {
    WorkerOptions w;
    w.module = resolveImplementation(implementation, executableDir() / "modules");
    // The student kit has no solutions/ and so no solutions module: say so,
    // instead of "build it first".
    if (implementation == "solutions" && !fs::exists(w.module) && !fs::exists(fs::path(root) / "solutions"))
      throw std::runtime_error("the reference solutions are not part of this kit (" + root +
                               " has no solutions/): grade your own code with --impl exercises, the default");
    w.jobs = jobs;
    w.timeout_seconds = timeout;
    w.sandbox = sandbox == "bwrap" ? Sandbox::Bwrap : sandbox == "none" ? Sandbox::None : Sandbox::Auto;
    w.trusted = implementation == "solutions";
    w.shuffle_seed = shuffle;
    return w;
  }
};

void addRoot(CLI::App* cmd, Common& c) {
  cmd->add_option("--root", c.root, "repository root holding exercises/ and solutions/")->capture_default_str();
}
void addWorkers(CLI::App* cmd, Common& c) {
  cmd->add_option("--jobs,-j", c.jobs, "scenes rendered at once")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--timeout", c.timeout, "seconds a scene may take before it is stopped")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--sandbox", c.sandbox,
                  "isolation of student code: bwrap (bubblewrap + rlimits), none (rlimits only) or auto "
                  "(bwrap when it works; the solutions run without it)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "bwrap", "none"}));
}
void addImpl(CLI::App* cmd, Common& c) {
  cmd->add_option("--impl", c.impl, "exercises (yours), solutions (the reference) or a path to a module .so")
      ->capture_default_str();
}

int listCommand(const Common& c, bool json, bool held_out) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : discoverScenes(c.root, held_out)) {
    const Scene s = loadScene(e.file);
    const Grading grading = sceneGrading(s);
    const auto functions = referenceCalls(e);
    const CallRoles roles = callRoles(grading, functions);
    if (json) {
      out.push_back({{"id", e.id()}, {"exercise", e.exercise}, {"title", s.title}, {"points", grading.points},
                     {"visibility", e.visibility == Visibility::Public ? "public" : "hidden"},
                     {"pipeline", std::string(scene_names::nameOf(scene_names::kPipelines, s.pipeline))},
                     {"functions", functions}, {"tests", roles.tests}, {"also_calls", roles.also_calls},
                     {"file", e.file.string()}});
    } else {
      std::cout << e.id() << (e.visibility == Visibility::Hidden ? " [held-out]" : "") << "  (" << grading.points
                << " pt)  " << s.title << "\n    tests: " << joinCalls(roles.tests) << "\n";
      if (!roles.also_calls.empty()) std::cout << "    also calls: " << joinCalls(roles.also_calls) << "\n";
    }
  }
  if (json) std::cout << out.dump(2) << "\n";
  return 0;
}

// SCENE may be a file or an id such as 01_color/parallelogram.
fs::path findScene(const Common& c, const std::string& scene) {
  if (fs::exists(scene)) return scene;
  for (const auto& e : discoverScenes(c.root, true))
    if (e.id() == scene || e.name == scene) return e.file;
  throw SceneError(scene, 0, 0, "no such scene file or scene id; `shadelab list` shows them");
}

int renderCommand(const Common& c, const std::string& scene_arg, const std::string& output) {
  const Scene scene = loadScene(findScene(c, scene_arg));
  const auto results = renderInWorkers({&scene}, c.workers(c.impl));
  const WorkerResult& r = results.front();
  if (r.outcome != Outcome::Rendered) {
    std::cerr << scene.id() << ": " << toString(r.outcome) << ": " << r.message << "\n";
    return 1;
  }
  writeImage(output, r.render.image);
  std::cout << "wrote " << output << " (" << scene.width << "x" << scene.height << ", " << r.render.milliseconds
            << " ms, " << r.render.gl.renderer << ")\n";
  for (const auto& e : r.render.gl_errors) std::cout << "GL reported " << e << " during the student's calls\n";
  return 0;
}

// What `shadelab grade` was asked for, beside the common options.
struct GradeRequest {
  std::vector<std::string> patterns;
  std::string exercise;  // --exercise: its scenes and only its unit tests
  std::string report, json, summary;
  bool held_out = false, unit_tests = false, localise = true;
  bool full_marks = false;  // exit 0 only at full marks (GitHub Classroom's tests)
};

int gradeCommand(const Common& c, GradeRequest request) {
  if (!request.exercise.empty()) {
    if (!fs::is_directory(fs::path(c.root) / "exercises" / request.exercise)) {
      std::cerr << "error: no exercise '" << request.exercise << "' in " << c.root
                << "/exercises; `shadelab list` shows them (e.g. 01_color)\n";
      return 2;
    }
    request.patterns.push_back(request.exercise + "/*");
  }
  GradeOptions options;
  options.root = c.root;
  options.implementation = c.impl;
  options.workers = c.workers(c.impl);
  options.patterns = request.patterns;
  options.include_held_out = request.held_out;
  options.report_dir = request.report;
  if (request.unit_tests) options.unit_tests_dir = executableDir() / "tests";
  if (!request.exercise.empty()) options.unit_exercises = {request.exercise};
  // Where the reference is built (not in the student kit), failing scenes are localised by substitution.
  const fs::path reference = resolveImplementation("solutions", executableDir() / "modules");
  if (request.localise && c.impl != "solutions" && fs::exists(reference)) options.reference_module = reference;
  const GradeRun run = grade(options);
  if (run.scenes.empty()) {
    std::cerr << "no scene matches";
    for (const auto& p : request.patterns) std::cerr << " '" << p << "'";
    std::cerr << "; `shadelab list` shows them\n";
    return 2;
  }
  printTable(run, std::cout);
  if (!request.report.empty()) {
    writeReportFolder(run, request.report);
    std::cout << "report: " << (fs::path(request.report) / "index.html").string()
              << " (and results.json, junit.xml, gradescope.json)\n";
  }
  if (!request.json.empty()) writeJsonReport(run, request.json);
  if (!request.summary.empty()) {  // appended: $GITHUB_STEP_SUMMARY gathers every step's
    std::ofstream out(request.summary, std::ios::app);
    out << markdownSummary(run) << "\n";
    if (!out) throw std::runtime_error(request.summary + ": cannot append the summary");
  }
  if (request.full_marks) return run.points >= run.max_points - 1e-9 ? 0 : 1;
  return run.allPassed() ? 0 : 1;
}

// Any two images, with a scene's tolerance (or the built-in one, which is the
// documented default, docs/grading.md): the verdict,
// the metrics and the points, for instructors checking a tolerance.
int compareCommand(const Common& c, const std::string& actual_file, const std::string& expected_file,
                   const std::string& scene_arg, const std::string& json) {
  Tolerance tolerance;
  double max_points = 1;
  if (!scene_arg.empty()) {
    const Grading grading = sceneGrading(loadScene(findScene(c, scene_arg)));
    tolerance = grading.tolerance;
    max_points = grading.points;
  }
  const Image actual = readImage(actual_file), expected = readImage(expected_file);
  const Comparison r = compareImages(actual, expected, tolerance);
  const double points = r.credit * max_points;
  std::cout << toString(r.verdict) << ": " << r.reason << "\n";
  if (r.same_size) {
    std::cout << "  max error " << r.max_error << "/255, mean " << r.mean_error << "/255, RMSE " << r.rmse
              << "/255, PSNR " << r.psnr << " dB; after +-" << tolerance.position_tolerance << " px: max "
              << r.matched_max_error << "/255, RMSE " << r.matched_rmse << "/255, failing " << 100 * r.failing_fraction
              << "% (a single-colour image would fail " << 100 * r.constant_image_fraction << "%)\n";
    for (const auto& p : r.worst)
      std::cout << "  (" << p.x << ", " << p.y << ") error " << p.error << "/255 (in place " << p.raw_error << ")\n";
  }
  std::cout << points << "/" << max_points << " points\n";
  if (!json.empty()) {
    nlohmann::json record = comparisonJson(r);
    record["tolerance"] = toleranceJson(tolerance);
    record["points"] = points;
    record["max_points"] = max_points;
    writeFileAtomically(json, record.dump(2) + "\n");
  }
  return r.passed ? 0 : 1;
}

struct SweepRequest {
  std::string scene, out;
  std::vector<std::string> params;  // NAME=V1,V2,...
  int repeats = 5;
  std::uint64_t seed = 1;
};

SweepParameter parseSweepParameter(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--param " + text + ": write NAME=V1,V2,... (e.g. --param supersampling=1,2,4)");
  SweepParameter p{text.substr(0, eq), {}};
  std::string rest = text.substr(eq + 1);
  for (std::size_t at = 0; at <= rest.size();) {
    const auto comma = std::min(rest.find(',', at), rest.size());
    if (comma > at) p.values.push_back(rest.substr(at, comma - at));
    at = comma + 1;
  }
  return p;
}

int sweepCommand(const Common& c, const SweepRequest& request) {
  const fs::path file = findScene(c, request.scene);
  const Scene scene = loadScene(file);
  SweepOptions options;
  options.workers = c.workers(c.impl);
  options.repeats = request.repeats;
  options.seed = request.seed;
  options.tolerance = sceneGrading(scene).tolerance;
  for (const auto& text : request.params) options.parameters.push_back(parseSweepParameter(text));
  for (const auto& e : discoverScenes(c.root, true))
    if (fs::weakly_canonical(e.file) == fs::weakly_canonical(file) && fs::exists(e.reference)) {
      options.reference = readImage(e.reference);
      options.envelope = loadEnvelope(e);
    }
  const SweepResult result = sweep(scene, options);
  printSweep(result, std::cout);
  if (!request.out.empty()) {
    writeSweep(result, request.out);
    std::cout << "wrote " << (fs::path(request.out) / "index.html").string()
              << " (the chart and the table), sweep.csv and sweep.json\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // build/shadelab (launcher.cpp) has set the tunable and started `view` itself;
  // run as shadelab-cli, it turns the tunable on here.
  shadelab::enableHugePageMalloc(argv);  // docs/performance.md
  CLI::App app{"shadelab: color, lighting and texture exercises with automated grading"};
  app.require_subcommand(1);
  app.footer("shadelab view [SCENE...]: the interactive viewer (docs/viewer.md)");
  Common common;

  auto* list = app.add_subcommand("list", "exercises and scenes, their points and the functions each calls");
  bool list_json = false, list_held_out = false;
  list->add_flag("--json", list_json, "print JSON");
  list->add_flag("--held-out", list_held_out, "include held-out scenes (instructors)");
  addRoot(list, common);

  auto* render = app.add_subcommand("render", "render one scene to an image");
  std::string render_scene, render_out;
  render->add_option("scene", render_scene, "scene file or id (e.g. 01_color/parallelogram)")->required();
  render->add_option("-o,--output", render_out, "output image (.png, .exr, ...)")->required();
  addImpl(render, common);
  addRoot(render, common);
  addWorkers(render, common);

  auto* grade_cmd = app.add_subcommand("grade", "render every scene, compare with its reference, score it");
  GradeRequest grade_request;
  grade_cmd->add_option("--scenes", grade_request.patterns,
                        "only scenes whose id, exercise or name matches (shell patterns)");
  grade_cmd->add_option("--exercise", grade_request.exercise,
                        "only this exercise (e.g. 01_color): its scenes, and with --unit-tests only its unit tests");
  grade_cmd->add_option("--report", grade_request.report,
                        "folder for index.html, results.json, junit.xml, gradescope.json and the images");
  grade_cmd->add_option("--json", grade_request.json, "also write the JSON record here");
  grade_cmd->add_option("--summary", grade_request.summary,
                        "append a Markdown summary to this file (e.g. $GITHUB_STEP_SUMMARY)");
  grade_cmd->add_flag("--held-out", grade_request.held_out, "include held-out scenes (instructors)");
  grade_cmd->add_flag("--unit-tests", grade_request.unit_tests,
                      "also run the exercises' unit tests: one point per task's group");
  grade_cmd->add_flag("--full-marks", grade_request.full_marks,
                      "exit 0 only when every point is earned (not only when every scene is accepted)");
  bool no_localise = false;
  grade_cmd->add_flag("--no-localise", no_localise,
                      "do not re-render failing scenes with the reference's functions to find the faulty one");
  grade_cmd->add_option("--shuffle", common.shuffle,
                        "render the scenes in an order shuffled by this seed; the results must not change");
  addImpl(grade_cmd, common);
  addRoot(grade_cmd, common);
  addWorkers(grade_cmd, common);

  auto* compare = app.add_subcommand("compare", "compare any two images with a scene's (or the default) tolerance");
  std::string compare_actual, compare_expected, compare_scene, compare_json;
  compare->add_option("actual", compare_actual, "the image to grade")->required()->check(CLI::ExistingFile);
  compare->add_option("expected", compare_expected, "the reference")->required()->check(CLI::ExistingFile);
  compare->add_option("--scene", compare_scene, "take the tolerance and points of this scene (file or id)");
  compare->add_option("--json", compare_json, "also write the result as JSON");
  addRoot(compare, common);

  auto* sweep_cmd = app.add_subcommand(
      "sweep", "error against render time over the parameters that trade one for the other (docs/error-vs-time.md)");
  SweepRequest sweep_request;
  sweep_cmd->add_option("scene", sweep_request.scene, "any scene, file or id")->required();
  sweep_cmd->add_option("--param", sweep_request.params,
                        "NAME=V1,V2,...: sweep these values (one value holds it there); repeatable")
      ->type_name("NAME=VALUES");
  sweep_cmd->add_option("--repeats", sweep_request.repeats, "renders per configuration, in interleaved rounds")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sweep_cmd->add_option("--seed", sweep_request.seed, "the order of the configurations within each round")
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep_request.out,
                        "folder for index.html (chart and table), sweep.csv and sweep.json");
  sweep_cmd->footer("Parameters:\n" + describeSweepParameters());
  addImpl(sweep_cmd, common);
  addRoot(sweep_cmd, common);
  addWorkers(sweep_cmd, common);

  auto* batch_cmd = app.add_subcommand("batch", "grade a class: every submission in a folder (docs/batch.md)");
  std::string batch_submissions, batch_out, batch_shard = "1/1";
  bool batch_no_unit_tests = false;
  batch_cmd->add_option("submissions", batch_submissions, "folder of submissions: folders, .zip or .tar.gz")
      ->check(CLI::ExistingDirectory);
  batch_cmd->add_option("--out", batch_out, "folder for the gradebook, records and feedback");
  batch_cmd->add_option("--shard", batch_shard, "grade the i-th of n deterministic parts of the class, e.g. 2/8")
      ->capture_default_str();
  batch_cmd->add_flag("--no-unit-tests", batch_no_unit_tests, "grade scenes only");
  std::vector<std::string> batch_patterns;
  batch_cmd->add_option("--scenes", batch_patterns, "only these scenes (shell patterns), e.g. '01_*'");
  addRoot(batch_cmd, common);
  addWorkers(batch_cmd, common);
  auto* batch_merge = batch_cmd->add_subcommand("merge", "join the --out folders of several shards");
  std::vector<std::string> merge_shards;
  std::string merge_out;
  batch_merge->add_option("shards", merge_shards, "the shards' --out folders")->required()->check(CLI::ExistingDirectory);
  batch_merge->add_option("--out", merge_out, "the merged folder")->required();

  auto* kit_cmd = app.add_subcommand("kit", "write the student kit: the repository without solutions/");
  std::string kit_out;
  bool kit_classroom = false;
  auto* export_cmd = app.add_subcommand("export", "the autograder for a course platform (docs/gradescope.md)");
  auto* export_gradescope = export_cmd->add_subcommand("gradescope", "Gradescope's autograder zip: setup.sh, run_autograder, the repository");
  std::string export_zip;
  export_gradescope->add_option("zip", export_zip, "the zip to write (e.g. autograder.zip)")->required();
  addRoot(export_gradescope, common);
  export_cmd->require_subcommand(1);
  kit_cmd->add_option("out", kit_out, "a new folder")->required();
  kit_cmd->add_flag("--classroom", kit_classroom,
                    "also a GitHub Classroom autograding workflow: one test per exercise (docs/classroom.md)");
  addRoot(kit_cmd, common);

  auto* refs = app.add_subcommand("refs", "reference images, made from the solutions");
  refs->require_subcommand(1);
  std::vector<std::string> refs_patterns, refs_kinds, refs_mistakes;
  auto* refs_update = refs->add_subcommand("update", "regenerate references from the solutions");
  auto* refs_check = refs->add_subcommand("check", "fail when a stored reference and the solutions disagree");
  auto* refs_lookalikes = refs->add_subcommand(
      "lookalikes", "pairs of known mistakes that render a scene the same, and the scene that tells them apart");
  addRoot(refs_lookalikes, common);
  for (auto* cmd : {refs_update, refs_check}) {
    cmd->add_option("--scenes", refs_patterns, "only these scenes (shell patterns)");
    cmd->add_option("--only", refs_kinds, "only these kinds (default: all; timings are the solutions' render times)")
        ->check(CLI::IsMember({"references", "terms", "mistakes", "envelopes", "timings"}));
    cmd->add_option("--mistake", refs_mistakes, "only these known mistakes' images (names in solutions/mistakes.json)");
    addRoot(cmd, common);
    addWorkers(cmd, common);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    requestedGlBackend();  // an unknown SHADELAB_GL is a usage error, before any work
    if (*list) return listCommand(common, list_json, list_held_out);
    if (*render) return renderCommand(common, render_scene, render_out);
    if (*grade_cmd) {
      grade_request.localise = !no_localise;
      return gradeCommand(common, grade_request);
    }
    if (*sweep_cmd) return sweepCommand(common, sweep_request);
    if (*batch_merge) {
      std::vector<fs::path> shards(merge_shards.begin(), merge_shards.end());
      return mergeBatches(shards, merge_out, std::cout);
    }
    if (*batch_cmd) {
      if (batch_submissions.empty() || batch_out.empty()) {
        std::cerr << "batch needs SUBMISSIONS and --out DIR (or: batch merge SHARD... --out DIR)\n";
        return 2;
      }
      BatchOptions options{common.root, batch_submissions, batch_out, executableDir(), common.workers("exercises"),
                           parseShard(batch_shard), !batch_no_unit_tests, batch_patterns};
      return runBatch(options, std::cout);
    }
    if (*export_gradescope) {
      return exportGradescope(common.root, export_zip, std::cout);
    }
    if (*kit_cmd)
      return writeKit({common.root, kit_out, kit_classroom, executableDir() / "modules", executableDir() / "tests"},
                      std::cout);
    if (*compare) return compareCommand(common, compare_actual, compare_expected, compare_scene, compare_json);
    const auto kind = [&](const char* k) {
      return refs_kinds.empty() || std::find(refs_kinds.begin(), refs_kinds.end(), k) != refs_kinds.end();
    };
    RefsOptions options{common.root, common.workers("solutions"), executableDir() / "modules", refs_patterns,
                        {kind("references"), kind("terms"), kind("mistakes"), kind("envelopes"), kind("timings")},
                        refs_mistakes};
    if (*refs_update) return updateReferences(options, std::cout);
    if (*refs_check) return checkReferences(options, std::cout);
    if (*refs_lookalikes) return printLookAlikes(common.root, std::cout);
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const ImageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}

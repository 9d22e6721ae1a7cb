// `shadelab grade --report R`: every report file, read the way its reader reads
// it. The HTML page is opened in headless Chromium (scripts/packages.txt): its
// script must run, and the screenshot must show the status colours and the
// renders.
#include "cli_support.h"
#include "shadelab/image.h"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <set>

using namespace e2e;

namespace {

// A mistake module graded on a few scenes: some fail, some pass.
struct Graded {
  fs::path dir;
  CommandResult run;
  nlohmann::json results;
};

const Graded& gradedNoNlGate() {
  static const Graded graded = [] {
    Graded g;
    g.dir = tempDir("report") / "R";
    g.run = runShadelab("grade --held-out --unit-tests --impl " + moduleFile("shadelab_mistake_NoNlGate").string() +
                        " --scenes '02_lighting/rim_light*' 01_color/parallelogram 02_lighting/clay_gouraud --report " +
                        g.dir.string());
    if (fs::exists(g.dir / "results.json")) g.results = readJson(g.dir / "results.json");
    return g;
  }();
  return graded;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

long count(const std::string& text, const std::string& what) {
  long n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(Report, FolderHoldsEveryFormat) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  EXPECT_EQ(g.run.exit_code, 1) << g.run.output;
  for (const char* file : {"index.html", "results.json", "junit.xml", "gradescope.json"})
    EXPECT_TRUE(fs::exists(g.dir / file)) << file << "\n" << g.run.output;
}

TEST(Report, ResultsNameTheMistakeAndTheWrongTerm) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  bool named = false;
  for (const auto& s : g.results["scenes"]) {
    if (s["status"] != "fail") continue;
    for (const char* kind : {"actual", "expected", "difference", "heatmap"})
      EXPECT_TRUE(s["files"].contains(kind) && fs::exists(s["files"][kind].get<std::string>()))
          << s["id"] << " has no " << kind << " image";
    EXPECT_FALSE(s["metrics"]["worst_pixels"].empty()) << s["id"];
    if (s["mistake"].is_object() && s["mistake"]["name"] == "NoNlGate") named = true;
    std::map<std::string, bool> term_matches;
    for (const auto& t : s["terms"]) term_matches[t["term"]] = t["matches"];
    EXPECT_EQ(term_matches.size(), 4u) << s["id"] << ": a lit scene has four terms";
    EXPECT_FALSE(term_matches["specular"]) << s["id"] << ": the n.l gate is in the specular term";
    EXPECT_TRUE(term_matches["diffuse"]) << s["id"];
  }
  EXPECT_TRUE(named) << "the report names NoNlGate on a scene it breaks";
  EXPECT_FALSE(g.results["compiler"].get<std::string>().empty());
  EXPECT_FALSE(g.results["renderer"]["renderer"].get<std::string>().empty());
}

namespace {

// The attribute `name` of the first element that starts at `at` (or -1).
long attribute(const std::string& xml, std::size_t at, const std::string& name) {
  const std::size_t end = xml.find('>', at);
  const std::size_t found = xml.find(" " + name + "=\"", at);
  if (found == std::string::npos || found > end) return -1;
  return std::stol(xml.substr(found + name.size() + 3));
}

}  // namespace

TEST(Report, JunitCountsMatchTheResults) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  const std::string xml = readText(g.dir / "junit.xml");
  long failing = 0;
  for (const auto& s : g.results["scenes"]) failing += s["status"] != "pass" && s["status"] != "warn";
  for (const auto& u : g.results["unit_tests"]) failing += u["status"] != "pass";
  const long cases = long(g.results["scenes"].size() + g.results["unit_tests"].size());
  ASSERT_GT(g.results["unit_tests"].size(), 0u) << "the unit tests are part of this report";
  EXPECT_EQ(count(xml, "<testcase "), cases) << xml;
  EXPECT_EQ(count(xml, "<failure ") + count(xml, "<error "), failing) << xml;
  // The root's counts add up over every suite, the unit tests' included, and
  // each suite's over its own cases.
  const std::size_t root = xml.find("<testsuites ");
  ASSERT_NE(root, std::string::npos);
  EXPECT_EQ(attribute(xml, root, "tests"), cases);
  EXPECT_EQ(attribute(xml, root, "failures"), count(xml, "<failure "));
  EXPECT_EQ(attribute(xml, root, "errors"), count(xml, "<error "));
  long suite_tests = 0;
  for (std::size_t at = xml.find("<testsuite "); at != std::string::npos; at = xml.find("<testsuite ", at + 1)) {
    const std::size_t end = xml.find("</testsuite>", at);
    const std::string suite = xml.substr(at, end - at);
    ASSERT_GE(attribute(xml, at, "failures"), 0) << "every suite has its failures counted: " << suite.substr(0, 200);
    ASSERT_GE(attribute(xml, at, "errors"), 0) << suite.substr(0, 200);
    EXPECT_EQ(attribute(xml, at, "tests"), count(suite, "<testcase ")) << suite.substr(0, 200);
    EXPECT_EQ(attribute(xml, at, "failures"), count(suite, "<failure ")) << suite.substr(0, 200);
    EXPECT_EQ(attribute(xml, at, "errors"), count(suite, "<error ")) << suite.substr(0, 200);
    suite_tests += attribute(xml, at, "tests");
  }
  EXPECT_EQ(suite_tests, cases);
  EXPECT_NE(xml.find("<?xml version=\"1.0\""), std::string::npos);
  EXPECT_EQ(count(xml, "<testsuite "), count(xml, "</testsuite>"));
  EXPECT_EQ(xml.find("&#"), std::string::npos) << "no numeric escapes of control characters";
}

// Gradescope's documented results.json (its autograder specification): the
// keys it reads, their types, and the values of status and visibility.
namespace {

void expectGradescopeSchema(const nlohmann::json& gs) {
  const std::set<std::string> top = {"score", "execution_time", "output", "output_format", "test_output_format",
                                     "test_name_format", "visibility", "stdout_visibility", "extra_data", "tests",
                                     "leaderboard"};
  const std::set<std::string> test = {"score", "max_score", "status", "name", "name_format", "number", "output",
                                      "output_format", "tags", "visibility", "extra_data"};
  const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};
  ASSERT_TRUE(gs.is_object());
  for (const auto& [key, value] : gs.items()) EXPECT_TRUE(top.count(key)) << "unknown top-level key " << key;
  EXPECT_TRUE(gs.contains("score") || std::all_of(gs["tests"].begin(), gs["tests"].end(),
                                                  [](const nlohmann::json& t) { return t.contains("score"); }))
      << "a total, or a score on every test";
  EXPECT_TRUE(visibilities.count(gs.value("visibility", "visible")));
  EXPECT_TRUE(visibilities.count(gs.value("stdout_visibility", "visible")));
  ASSERT_TRUE(gs["tests"].is_array());
  for (const auto& t : gs["tests"]) {
    for (const auto& [key, value] : t.items()) EXPECT_TRUE(test.count(key)) << "unknown test key " << key;
    EXPECT_TRUE(t["name"].is_string());
    EXPECT_TRUE(t["score"].is_number() && t["max_score"].is_number()) << t;
    EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed") << t;
    EXPECT_TRUE(t["output"].is_string());
    EXPECT_TRUE(visibilities.count(t.value("visibility", "visible"))) << t;
  }
}

}  // namespace

TEST(Report, GradescopeScoresAddUpAndHideHeldOutUntilPublished) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  const nlohmann::json gs = readJson(g.dir / "gradescope.json");
  expectGradescopeSchema(gs);
  double sum = 0, visible = 0, visible_max = 0;
  int visible_scenes = 0, visible_passed = 0;
  for (const auto& t : gs["tests"]) {
    EXPECT_LE(t["score"].get<double>(), t["max_score"].get<double>()) << t["name"];
    EXPECT_GE(t["score"].get<double>(), 0);
    EXPECT_TRUE(t["visibility"] == "visible" || t["visibility"] == "after_published") << t;
    EXPECT_FALSE(t["output"].get<std::string>().empty());
    sum += t["score"].get<double>();
    if (t["visibility"] == "visible") {
      visible += t["score"].get<double>();
      visible_max += t["max_score"].get<double>();
      if (t["name"].get<std::string>().rfind("unit tests ", 0) != 0) {
        ++visible_scenes;
        visible_passed += t["status"] == "passed";
      }
    }
  }
  EXPECT_NEAR(sum, g.results["points"].get<double>(), 1e-9) << "Gradescope's sum of the tests is the grade";
  EXPECT_FALSE(gs.contains("score")) << "a total would reveal the held-out points before publication";
  bool held_out = false;
  for (const auto& t : gs["tests"])
    if (t["name"].get<std::string>().find("rim_light_gate_gouraud") != std::string::npos)
      held_out = t["visibility"] == "after_published";
  EXPECT_TRUE(held_out) << "the held-out scene is hidden until grades are published";
  // The summary students see before publication counts the visible tests only.
  char expected[200];
  std::snprintf(expected, sizeof expected, "%d of %d visible scenes pass; %.2f of %.2f points in the visible tests.",
                visible_passed, visible_scenes, visible, visible_max);
  EXPECT_EQ(gs["output"], expected);
  EXPECT_LT(visible_max, g.results["max_points"].get<double>()) << "held-out points are in this run";
}

TEST(Report, ChromiumRunsThePageScriptAndShowsEveryCard) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  ASSERT_TRUE(haveChromium()) << "chromium is missing: run scripts/setup (it installs scripts/packages.txt)";
  const Graded& g = gradedNoNlGate();
  const std::string dom = chromium("--dump-dom file://" + fs::absolute(g.dir / "index.html").string());
  EXPECT_NE(dom.find("data-ready=\"yes\""), std::string::npos) << "the page's script did not run:\n" << dom.substr(0, 2000);
  EXPECT_EQ(count(dom, "<article class=\"card"), long(g.results["scenes"].size()));
  EXPECT_NE(dom.find("Looks like a known mistake"), std::string::npos);
  EXPECT_NE(dom.find("Lighting terms, each alone"), std::string::npos);
  EXPECT_NE(dom.find("llvmpipe"), std::string::npos) << "the report notes the renderer";
}

TEST(Report, ChromiumScreenshotShowsStatusColoursAndRenders) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  ASSERT_TRUE(haveChromium()) << "chromium is missing: run scripts/setup (it installs scripts/packages.txt)";
  const Graded& g = gradedNoNlGate();
  const fs::path shot = g.dir.parent_path() / "report.png";
  chromium("--window-size=1200,3200 --screenshot=" + shot.string() + " file://" +
           fs::absolute(g.dir / "index.html").string());
  ASSERT_TRUE(fs::exists(shot)) << "chromium wrote no screenshot";
  const shadelab::Image image = shadelab::readImage(shot);
  EXPECT_EQ(image.width, 1200);
  // Tall enough for the unit-test table and the first cards below it.
  // The fail badge (#cf222e), the pass badge (#1a7f37), and the lit renders: a
  // lot of near-black (the images' background) and some bright blue-white
  // light on the spheres.
  long red = 0, green = 0, dark = 0, lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const shadelab::Color4 c = image.color(x, y);
      const int r = shadelab::toUnorm8(c.r), gr = shadelab::toUnorm8(c.g), b = shadelab::toUnorm8(c.b);
      red += std::abs(r - 0xcf) < 8 && std::abs(gr - 0x22) < 8 && std::abs(b - 0x2e) < 8;
      green += std::abs(r - 0x1a) < 8 && std::abs(gr - 0x7f) < 8 && std::abs(b - 0x37) < 8;
      dark += r < 12 && gr < 12 && b < 12;
      lit += b > 180 && r > 120 && x > 50 && y > 500;
    }
  EXPECT_GT(red, 200) << "fail badges and card borders";
  EXPECT_GT(green, 200) << "the pass badge";
  EXPECT_GT(dark, 40000) << "the renders' black backgrounds";
  EXPECT_GT(lit, 500) << "lit sphere pixels";
}

TEST(Report, SolutionsReportHasEveryFileAndOnlyPassingCards) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  ASSERT_TRUE(haveChromium()) << "chromium is missing: run scripts/setup (it installs scripts/packages.txt)";
  const fs::path dir = tempDir("report-solutions") / "R";
  const CommandResult run = runShadelab("grade --impl solutions --scenes '01_color/*' --report " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file : {"index.html", "results.json", "junit.xml", "gradescope.json"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  const std::string dom = chromium("--dump-dom file://" + fs::absolute(dir / "index.html").string());
  EXPECT_NE(dom.find("data-ready=\"yes\""), std::string::npos);
  EXPECT_GT(count(dom, "<article class=\"card pass"), 10);
  EXPECT_EQ(count(dom, "<article class=\"card fail"), 0);
  const nlohmann::json gs = readJson(dir / "gradescope.json");
  double max = 0, score = 0;
  for (const auto& t : gs["tests"]) max += t["max_score"].get<double>(), score += t["score"].get<double>();
  EXPECT_EQ(score, max) << "full marks";
}

// The render-time section: the slowest scenes beside the solutions' times
// (refs/timings.json), and the error-against-time chart, drawn by Chart.js
// (it sizes the canvas when it draws), only where some scene has an error.
TEST(Report, TimingNamesTheSlowestScenesAndChartsErrorsOnlyWhereThereAreSome) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  ASSERT_TRUE(haveChromium()) << "chromium is missing: run scripts/setup (it installs scripts/packages.txt)";
  const Graded& g = gradedNoNlGate();
  EXPECT_FALSE(g.results["machine"].get<std::string>().empty());
  EXPECT_FALSE(g.results["reference_timing_machine"].get<std::string>().empty());
  for (const auto& s : g.results["scenes"])
    if (s["status"] == "pass" || s["status"] == "fail")
      EXPECT_GT(s["reference_render_ms"].get<double>(), 0) << s["id"] << ": every scene has the solutions' time";
  const std::string page = readText(g.dir / "index.html");
  const auto slowest = page.find("<ol class=\"slowest\">");
  ASSERT_NE(slowest, std::string::npos);
  const long named = count(page.substr(slowest, page.find("</ol>", slowest) - slowest), "<li>");
  EXPECT_EQ(named, std::min<long>(5, g.results["scenes"].size())) << "the slowest five";
  EXPECT_NE(page.find("(the reference: "), std::string::npos);
  EXPECT_TRUE(fs::exists(g.dir / "chart.min.js")) << "Chart.js beside the page";
  const std::string dom = chromium("--dump-dom file://" + fs::absolute(g.dir / "index.html").string());
  const std::regex drawn("<canvas id=\"chart\"[^>]*style=\"display: block; box-sizing: border-box;");
  EXPECT_TRUE(std::regex_search(dom, drawn)) << "Chart.js drew the chart";

  const fs::path clean = tempDir("report-clean") / "R";
  const CommandResult run = runShadelab("grade --impl solutions --scenes 01_color/parallelogram 01_color/triangle_smooth_3f --report " +
                                        clean.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string quiet = readText(clean / "index.html");
  EXPECT_EQ(quiet.find("<canvas"), std::string::npos) << "nothing to chart when every error is 0";
  EXPECT_NE(quiet.find("no error to chart"), std::string::npos);
  EXPECT_NE(quiet.find("<ol class=\"slowest\">"), std::string::npos) << "the slowest scenes are still named";
}

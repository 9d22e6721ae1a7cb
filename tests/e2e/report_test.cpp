// `shadelab grade --report R`: every report file, read the way its reader reads
// it. The HTML page is opened in headless Chromium (scripts/packages.txt): its
// script must run, and the screenshot must show the status colours and the
// renders.
#include "cli_support.h"
#include "shadelab/image.h"

#include <regex>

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
    g.run = runShadelab("grade --held-out --impl " + moduleFile("shadelab_mistake_NoNlGate").string() +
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

// Runs Chromium headless on a local file; returns its stdout.
std::string chromium(const std::string& arguments) {
  const std::string command =
      "timeout 90 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars " +
      arguments + " 2>/dev/null";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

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

TEST(Report, JunitCountsMatchTheResults) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  const std::string xml = readText(g.dir / "junit.xml");
  long failing = 0;
  for (const auto& s : g.results["scenes"]) failing += s["status"] != "pass" && s["status"] != "warn";
  EXPECT_EQ(count(xml, "<testcase "), long(g.results["scenes"].size())) << xml;
  EXPECT_EQ(count(xml, "<failure ") + count(xml, "<error "), failing) << xml;
  EXPECT_NE(xml.find("<?xml version=\"1.0\""), std::string::npos);
  EXPECT_EQ(count(xml, "<testsuite "), count(xml, "</testsuite>"));
  EXPECT_EQ(xml.find("&#"), std::string::npos) << "no numeric escapes of control characters";
}

TEST(Report, GradescopeScoresAddUpAndHideHeldOutUntilPublished) {
  if (!haveSolutions()) GTEST_SKIP() << "no mistake modules (student kit)";
  const Graded& g = gradedNoNlGate();
  const nlohmann::json gs = readJson(g.dir / "gradescope.json");
  double sum = 0;
  for (const auto& t : gs["tests"]) {
    EXPECT_LE(t["score"].get<double>(), t["max_score"].get<double>()) << t["name"];
    EXPECT_GE(t["score"].get<double>(), 0);
    EXPECT_TRUE(t["visibility"] == "visible" || t["visibility"] == "after_published") << t;
    EXPECT_FALSE(t["output"].get<std::string>().empty());
    sum += t["score"].get<double>();
  }
  EXPECT_NEAR(gs["score"].get<double>(), sum, 1e-9);
  EXPECT_NEAR(gs["score"].get<double>(), g.results["points"].get<double>(), 1e-9);
  bool held_out = false;
  for (const auto& t : gs["tests"])
    if (t["name"].get<std::string>().find("rim_light_gate_gouraud") != std::string::npos)
      held_out = t["visibility"] == "after_published";
  EXPECT_TRUE(held_out) << "the held-out scene is hidden until grades are published";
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
  chromium("--window-size=1200,1800 --screenshot=" + shot.string() + " file://" +
           fs::absolute(g.dir / "index.html").string());
  ASSERT_TRUE(fs::exists(shot)) << "chromium wrote no screenshot";
  const shadelab::Image image = shadelab::readImage(shot);
  EXPECT_EQ(image.width, 1200);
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
  double max = 0;
  for (const auto& t : gs["tests"]) max += t["max_score"].get<double>();
  EXPECT_EQ(gs["score"].get<double>(), max) << "full marks";
}

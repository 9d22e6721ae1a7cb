// `shadelab sweep`: one colour, one lighting and one texture scene swept with
// the solutions. The assertions on error use the errors (deterministic); those
// on time only check that every configuration was timed in every round and
// that the frontier is what its definition says.
#include "cli_support.h"
#include "shadelab/image.h"

#include <map>

using namespace e2e;

namespace {

struct Swept {
  fs::path dir;
  CommandResult run;
  nlohmann::json json;
};

const Swept& swept(const std::string& scene, const std::string& extra = "") {
  static std::map<std::string, Swept> cache;
  const std::string key = scene + extra;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Swept s;
  s.dir = tempDir("sweep-" + std::to_string(cache.size()));
  s.run = runShadelab("sweep " + scene + " --impl solutions --out " + s.dir.string() + " " + extra);
  if (fs::exists(s.dir / "sweep.json")) s.json = readJson(s.dir / "sweep.json");
  return cache[key] = s;
}

// The point whose settings include all of `settings`.
const nlohmann::json& point(const Swept& s, const std::map<std::string, std::string>& settings) {
  for (const auto& p : s.json["points"]) {
    bool all = true;
    for (const auto& [name, value] : settings) all = all && p["settings"].value(name, "") == value;
    if (all) return p;
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no point with these settings";
  return none;
}

double rmse(const Swept& s, const std::map<std::string, std::string>& settings) {
  const auto& p = point(s, settings);
  return p.is_null() || !p.contains("converged") ? -1 : p["converged"]["rmse"].get<double>();
}

bool passesReference(const Swept& s, const std::map<std::string, std::string>& settings) {
  const auto& p = point(s, settings);
  return !p.is_null() && p["reference"].is_object() && p["reference"]["passes"].get<bool>();
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(Sweep, LightingErrorFallsWithTessellationAndPerPixelShading) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Swept& s = swept("02_lighting/coarse_highlight_gouraud");
  ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
  EXPECT_EQ(s.json["kind"], "lighting");
  ASSERT_EQ(s.json["points"].size(), 30u) << "pipeline 2 x tessellation 5 x supersampling 3\n" << s.run.output;
  const std::vector<std::string> tessellations = {"0.25", "0.5", "1", "2", "4"};
  for (const char* pipeline : {"gouraud", "phong"})
    for (std::size_t i = 0; i + 1 < tessellations.size(); ++i)
      EXPECT_GT(rmse(s, {{"pipeline", pipeline}, {"tessellation", tessellations[i]}, {"supersampling", "1"}}),
                rmse(s, {{"pipeline", pipeline}, {"tessellation", tessellations[i + 1]}, {"supersampling", "1"}}))
          << pipeline << " at tessellation " << tessellations[i] << "\n" << s.run.output;
  for (const auto& t : tessellations)
    EXPECT_GT(rmse(s, {{"pipeline", "gouraud"}, {"tessellation", t}, {"supersampling", "1"}}),
              rmse(s, {{"pipeline", "phong"}, {"tessellation", t}, {"supersampling", "1"}}) * 0.9)
        << "per-pixel shading is no worse than per-vertex at tessellation " << t;
  EXPECT_LT(10 * rmse(s, {{"pipeline", "phong"}, {"tessellation", "4"}, {"supersampling", "4"}}),
            rmse(s, {{"pipeline", "gouraud"}, {"tessellation", "0.25"}, {"supersampling", "1"}}));
  // The sweep remakes the scene faithfully: its own settings render the reference.
  EXPECT_TRUE(passesReference(s, {{"pipeline", "gouraud"}, {"tessellation", "1"}, {"supersampling", "1"}}));
  EXPECT_FALSE(passesReference(s, {{"pipeline", "gouraud"}, {"tessellation", "4"}, {"supersampling", "1"}}));
  EXPECT_EQ(s.json["converged"]["settings"]["pipeline"], "phong");
  EXPECT_EQ(s.json["converged"]["settings"]["supersampling"], "8");
}

TEST(Sweep, TextureErrorFallsWithMipmapsAndSupersampling) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Swept& s = swept("03_texture/horizon_gl");
  ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
  EXPECT_EQ(s.json["kind"], "texture");
  ASSERT_EQ(s.json["points"].size(), 18u) << "min_filter 6 x supersampling 3\n" << s.run.output;
  EXPECT_EQ(s.json["parameters"][0]["name"], "min_filter") << "the chart's series";
  for (const char* k : {"1", "2", "4"}) {
    EXPECT_LT(rmse(s, {{"min_filter", "linear_mipmap_linear"}, {"supersampling", k}}) * 1.5,
              rmse(s, {{"min_filter", "linear"}, {"supersampling", k}}))
        << "mipmaps remove the far aliasing at supersampling " << k;
    EXPECT_LT(rmse(s, {{"min_filter", "linear_mipmap_linear"}, {"supersampling", k}}),
              rmse(s, {{"min_filter", "nearest_mipmap_nearest"}, {"supersampling", k}}));
  }
  for (const char* filter : {"nearest", "linear", "linear_mipmap_linear"})
    EXPECT_LT(rmse(s, {{"min_filter", filter}, {"supersampling", "4"}}) * 1.5,
              rmse(s, {{"min_filter", filter}, {"supersampling", "1"}}))
        << filter;
  EXPECT_TRUE(passesReference(s, {{"min_filter", "linear"}, {"supersampling", "1"}})) << "the scene's own filter";
  EXPECT_FALSE(passesReference(s, {{"min_filter", "linear_mipmap_linear"}, {"supersampling", "1"}}));
}

TEST(Sweep, ColourErrorFallsWithImageSizeAndSupersampling) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Swept& s = swept("01_color/triangle_smooth_3f");
  ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
  EXPECT_EQ(s.json["kind"], "colour");
  ASSERT_EQ(s.json["points"].size(), 9u) << "size 3 x supersampling 3\n" << s.run.output;
  for (const char* size : {"0.25", "0.5", "1"})
    EXPECT_GT(rmse(s, {{"size", size}, {"supersampling", "1"}}), rmse(s, {{"size", size}, {"supersampling", "4"}}))
        << "anti-aliased edges at size " << size;
  for (const char* k : {"1", "2", "4"})
    EXPECT_GT(rmse(s, {{"size", "0.25"}, {"supersampling", k}}), rmse(s, {{"size", "1"}, {"supersampling", k}}));
  EXPECT_TRUE(passesReference(s, {{"size", "1"}, {"supersampling", "1"}}));
  EXPECT_FALSE(passesReference(s, {{"size", "0.5"}, {"supersampling", "1"}}));
}

// Every configuration rendered once per round (5 by default); the frontier is
// the set of points with less error than every faster one, and it spans a
// real fall in error.
TEST(Sweep, EveryConfigurationIsTimedInEveryRoundAndTheFrontierHoldsItsDefinition) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  for (const char* scene : {"01_color/triangle_smooth_3f", "02_lighting/coarse_highlight_gouraud", "03_texture/horizon_gl"}) {
    const Swept& s = swept(scene);
    ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
    EXPECT_EQ(s.json["repeats"], 5);
    EXPECT_FALSE(s.json["machine"]["cpu"].get<std::string>().empty());
    EXPECT_FALSE(s.json["machine"]["renderer"].get<std::string>().empty());
    std::vector<const nlohmann::json*> frontier;
    double previous_median = 0;
    for (const auto& p : s.json["points"]) {
      ASSERT_FALSE(p.contains("failure")) << scene << ": " << p.dump();
      ASSERT_EQ(p["wall_ms_samples"].size(), 5u) << p["label"];
      const double median = p["wall_ms"]["median"], lo = p["wall_ms"]["min"], hi = p["wall_ms"]["max"];
      EXPECT_LE(lo, median);
      EXPECT_LE(median, hi);
      EXPECT_GT(p["cpu_ms"]["median"].get<double>(), 0);
      EXPECT_GE(median, previous_median) << "points come fastest first";
      previous_median = median;
      if (p["frontier"].get<bool>()) frontier.push_back(&p);
      EXPECT_FALSE(p["frontier"].get<bool>() && p["within_noise"].get<bool>());
      // On the frontier exactly when nothing faster has as little error.
      bool beaten = false;
      for (const auto& q : s.json["points"])
        beaten = beaten || (q["wall_ms"]["median"].get<double>() < median && q["converged"]["rmse"] <= p["converged"]["rmse"]);
      EXPECT_EQ(p["frontier"].get<bool>(), !beaten) << scene << ": " << p["label"];
    }
    ASSERT_GE(frontier.size(), 3u) << s.run.output;
    EXPECT_LT(3 * (*frontier.back())["converged"]["rmse"].get<double>(), (*frontier.front())["converged"]["rmse"].get<double>())
        << scene << ": error falls as time rises\n" << s.run.output;
    const std::string csv = readText(s.dir / "sweep.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), long(s.json["points"].size()) + 1);
    EXPECT_TRUE(fs::exists(s.dir / "index.html"));
    EXPECT_TRUE(fs::exists(s.dir / "chart.min.js")) << "Chart.js beside the page (libjs-chart.js)";
  }
}

TEST(Sweep, CommandLineParametersReplaceAddAndHold) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const Swept& s = swept("02_lighting/coarse_highlight_gouraud",
                         "--param tessellation=1,4 --param supersampling=1 --param specular=blinn,phong --repeats 2");
  ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
  std::vector<std::string> axes;
  for (const auto& a : s.json["parameters"]) axes.push_back(a["name"]);
  EXPECT_EQ(axes, (std::vector<std::string>{"pipeline", "tessellation", "specular"}));
  EXPECT_EQ(s.json["held"]["supersampling"], "1");
  ASSERT_EQ(s.json["points"].size(), 8u);
  for (const auto& p : s.json["points"]) EXPECT_EQ(p["wall_ms_samples"].size(), 2u);
  EXPECT_EQ(s.json["converged"]["settings"]["specular"], "blinn") << "the converged render keeps the scene's model";
  EXPECT_EQ(s.json["converged"]["settings"]["supersampling"], "1") << "held";
  EXPECT_GT(rmse(s, {{"specular", "phong"}, {"pipeline", "phong"}, {"tessellation", "4"}}),
            rmse(s, {{"specular", "blinn"}, {"pipeline", "phong"}, {"tessellation", "4"}}));
}

TEST(Sweep, BadParametersAreRefusedWithWhatIsAccepted) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  const fs::path out = tempDir("sweep-bad") / "out";
  struct Case {
    std::string arguments, says;
  };
  const Case cases[] = {
      {"--param bogus=1,2", "sweep has no parameter \"bogus\""},
      {"--param bogus=1,2", "supersampling: render k x k pixels"},
      {"--param supersampling=1,x", "supersampling takes numbers from 1 to 8; got \"x\""},
      {"--param supersampling=1,3.5", "supersampling takes integers 1 to 8"},
      {"--param size=0,1", "size takes numbers from 0.125 to 1; got \"0\""},
      {"--param min_filter=linear,cubic", "does not apply to this scene"},
      {"--param supersampling", "write NAME=V1,V2"},
      {"--param supersampling=", "names no value"},
      {"--param size=1 --param supersampling=2", "nothing to sweep"},
      {"--repeats 0", "--repeats"},
  };
  for (const auto& c : cases) {
    const CommandResult run = runShadelab("sweep 01_color/triangle_smooth_3f --impl solutions --out " + out.string() + " " + c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.says), std::string::npos) << c.arguments << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing written for a refused sweep";
  }
  const CommandResult filter = runShadelab("sweep 03_texture/horizon_gl --impl solutions --param min_filter=linear,cubic");
  EXPECT_EQ(filter.exit_code, 2);
  EXPECT_NE(filter.output.find("min_filter takes nearest, linear, nearest_mipmap_nearest"), std::string::npos) << filter.output;
}

// The chart in headless Chromium: Chart.js loads from the folder and draws
// every series' points; without Chart.js the page says what to install and
// keeps its table.
TEST(Sweep, ChartDrawsInChromiumAndSaysWhatIsMissingWithoutChartJs) {
  if (!haveSolutions()) GTEST_SKIP() << "no solutions/ (student kit)";
  ASSERT_TRUE(haveChromium()) << "chromium is missing: run scripts/setup (it installs scripts/packages.txt)";
  const Swept& s = swept("02_lighting/coarse_highlight_gouraud");
  ASSERT_EQ(s.run.exit_code, 0) << s.run.output;
  const fs::path shot = s.dir / "chart.png";
  chromium("--window-size=1100,760 --screenshot=" + shot.string() + " file://" + fs::absolute(s.dir / "index.html").string());
  ASSERT_TRUE(fs::exists(shot)) << "chromium wrote no screenshot";
  const shadelab::Image image = shadelab::readImage(shot);
  long red = 0, blue = 0, ink = 0;  // gouraud's and phong's point borders; the frontier's line
  for (int y = 200; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const shadelab::Color4 c = image.color(x, y);
      const int r = shadelab::toUnorm8(c.r), g = shadelab::toUnorm8(c.g), b = shadelab::toUnorm8(c.b);
      red += std::abs(r - 0xcf) < 10 && std::abs(g - 0x22) < 10 && std::abs(b - 0x2e) < 10;
      blue += std::abs(r - 0x09) < 10 && std::abs(g - 0x69) < 10 && std::abs(b - 0xda) < 10;
      ink += r < 0x30 && g < 0x30 && b < 0x30;
    }
  EXPECT_GT(red, 150) << "gouraud's points and error bars";
  EXPECT_GT(blue, 150) << "phong's points and error bars";
  EXPECT_GT(ink, 400) << "the frontier and the axis labels";
  const std::string dom = chromium("--dump-dom file://" + fs::absolute(s.dir / "index.html").string());
  // (The script's own text holds the no-chart message; the chart's box is what is replaced.)
  EXPECT_NE(dom.find("<div id=\"chart-box\"><canvas id=\"chart\""), std::string::npos) << "Chart.js was found";
  EXPECT_NE(dom.find("style=\"display: block; box-sizing: border-box;"), std::string::npos) << "and sized the canvas it drew";

  const fs::path bare = tempDir("sweep-no-chartjs");
  const CommandResult run = runShadelab("sweep 01_color/triangle_smooth_3f --impl solutions --repeats 1 --out " +
                                        bare.string() + " --param size=0.5,1 --param supersampling=1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  fs::remove(bare / "chart.min.js");
  const std::string without = chromium("--dump-dom file://" + fs::absolute(bare / "index.html").string());
  EXPECT_EQ(without.find("<div id=\"chart-box\">"), std::string::npos) << "replaced by what to install";
  EXPECT_NE(without.find("\n<p class=\"no-chart\">The chart needs Chart.js"), std::string::npos) << without.substr(0, 3000);
  EXPECT_NE(without.find("<table id=\"points\""), std::string::npos) << "the table stays";
}

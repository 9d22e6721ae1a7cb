// `shadelab batch`: a class of submissions made from the repository's own
// sources (the solutions, the stubs, the solutions with one known mistake, a
// syntax error, a copy-the-solutions cheat, the hostile corpus), graded on
// exercise 01's scenes and the unit tests to keep the test short.
#include "cli_support.h"
#include "shadelab/api/ex01_color.h"
#include "exercise_sources.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <random>
#include <set>
#include <string_view>
#include <thread>

using namespace e2e;

// Exercise 01's unit-tested (math-track) tasks, from its declaration list.
#define SHADELAB_COUNT_MATH(tag, name, track) +(std::string_view(#track) == "Math" ? 1 : 0)
constexpr int kEx01MathTasks = 0 SHADELAB_EX01_FUNCTIONS(SHADELAB_COUNT_MATH);
#undef SHADELAB_COUNT_MATH

namespace {

const fs::path kRoot = SHADELAB_SOURCE_ROOT;

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// A student's exercises/ folder: the solutions' sources as they are (each
// stands alone), each file optionally with lines put in front.
fs::path solutionsCopy(const fs::path& into, const std::map<std::string, std::string>& prefix = {}) {
  for (const std::string& file : exerciseSources()) {
    const auto it = prefix.find(file);
    writeText(into / "exercises" / file, (it == prefix.end() ? "" : it->second) + readText(kRoot / "solutions" / file));
  }
  return into;
}

// " exercises/01_color/color.cpp ...": the stubs' paths in the repository, for tar.
std::string stubFiles() {
  std::string files;
  for (const std::string& file : exerciseSources()) files += " exercises/" + file;
  return files;
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::map<std::string, std::vector<std::string>> gradebook(const fs::path& out) {
  std::map<std::string, std::vector<std::string>> rows;
  std::ifstream in(out / "gradebook.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows[fields.at(0)] = fields;
  }
  return rows;
}

// status and total per student
std::pair<std::string, double> result(const std::map<std::string, std::vector<std::string>>& book, const std::string& id) {
  const auto it = book.find(id);
  if (it == book.end()) return {"missing", -1};
  const std::string& total = it->second.at(it->second.size() - 3);
  return {it->second.at(1), total.empty() ? -1 : std::stod(total)};  // empty: not graded (the status says why)
}

std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, error);
       it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (error) break;
    const std::string name = it->path().string();
    if (name.find("/build") != std::string::npos || name.find("/.git") != std::string::npos) {
      it.disable_recursion_pending();
      continue;
    }
    files.insert(name);
  }
  return files;
}

std::string lineStartingWith(const std::string& text, const std::string& prefix) {
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

const std::string kScenes = " --scenes '01_color/*' --timeout 5 --jobs 2";

}  // namespace

TEST(Batch, ClassOfGoodStubBuggyBrokenAndCheatingSubmissions) {
  const fs::path dir = tempDir("batch-class"), subs = dir / "submissions", out = dir / "out";
  solutionsCopy(subs / "alice");
  // The stubs, as an archive.
  ASSERT_EQ(run("cd " + kRoot.string() + " && tar czf " + (subs / "bob.tar.gz").string() + stubFiles()), 0);
  // Three buggy solutions: one known mistake each.
  for (const char* m : {"WrongProvokingVertex", "NoNlGate", "FlippedV"})
    solutionsCopy(subs / (std::string("buggy_") + m),
                  {{"01_color/color.cpp", std::string("#define SHADELAB_MISTAKE \"") + m + "\"\n"},
                   {"02_lighting/lighting.cpp", std::string("#define SHADELAB_MISTAKE \"") + m + "\"\n"},
                   {"03_texture/texture.cpp", std::string("#define SHADELAB_MISTAKE \"") + m + "\"\n"}});
  // A syntax error in one file, as a zip: only that exercise scores 0.
  solutionsCopy(dir / "carol_src", {{"02_lighting/lighting.cpp", "int broken(\n"}});
  ASSERT_EQ(run("cd " + (dir / "carol_src").string() + " && cmake -E tar cf " + (subs / "carol.zip").string() +
                " --format=zip exercises"),
            0);
  // Including the instructor's solution by its absolute path: the compiler
  // runs where solutions/ is invisible.
  solutionsCopy(subs / "mallory", {{"01_color/color.cpp", "#include \"" + (kRoot / "solutions/01_color/color.cpp").string() +
                                                              "\"\n#if 0\n"}});
  writeText(subs / "mallory/exercises/01_color/color.cpp",
            readText(subs / "mallory/exercises/01_color/color.cpp") + "\n#endif\n");

  // A lighting.cpp from before EX2.17 existed: it compiles and links, and lacks one function.
  solutionsCopy(subs / "dave", {{"02_lighting/lighting.cpp", "#define setColorMaterial setColorMaterialUnknownToAnOlderKit\n"}});

  const auto repo_before = filesUnder(kRoot);
  // Exercise 01's scenes, one scene each mistake breaks (NoNlGate, FlippedV), and one that calls EX2.17.
  const CommandResult r = runShadelab("batch " + subs.string() + " --out " + out.string() + kScenes +
                                      " --scenes 02_lighting/rim_light_gate_phong 03_texture/magnify_nearest_phong"
                                      " 02_lighting/color_material_gl");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto book = gradebook(out);
  ASSERT_EQ(book.size(), 8u) << r.output;
  const auto [alice_status, alice] = result(book, "alice");
  EXPECT_EQ(alice_status, "graded");
  const double full = std::stod(book.at("alice").at(book.at("alice").size() - 2));
  EXPECT_EQ(alice, full) << "the solutions earn full marks\n" << r.output;
  EXPECT_EQ(result(book, "bob"), std::make_pair(std::string("graded"), 0.0)) << "the stubs earn nothing";
  // Columns: student, status, then points and maximum per exercise (sorted).
  const auto& carol = book.at("carol");
  EXPECT_EQ(carol.at(1), "compile error in 02_lighting/lighting.cpp");
  EXPECT_EQ(carol.at(2), book.at("alice").at(2)) << "exercise 01 compiled: full marks";
  EXPECT_EQ(carol.at(4), "0.00") << "exercise 02 did not compile";
  EXPECT_EQ(carol.at(5), book.at("alice").at(5));
  EXPECT_EQ(carol.at(6), book.at("alice").at(6)) << "exercise 03 compiled: full marks";
  const nlohmann::json carol_results = readJson(out / "students/carol/report/results.json");
  for (const auto& scene : carol_results["scenes"]) {
    const bool in_02 = scene["id"].get<std::string>().rfind("02_lighting/", 0) == 0;
    EXPECT_EQ(scene["status"] == "compile error", in_02) << scene.dump();
    if (in_02) {
      EXPECT_NE(scene["message"].get<std::string>().find("lighting.cpp:"), std::string::npos) << scene.dump();
    }
  }
  EXPECT_NE(readText(out / "students/carol/compile.log").find("error"), std::string::npos)
      << "the compiler's own words are kept for the student";
  EXPECT_TRUE(fs::exists(out / "students/carol/compile.html"));
  // The missing function costs the scene that calls it, not the module: every other scene grades.
  EXPECT_EQ(book.at("dave").at(1), "graded");
  for (const auto& scene : readJson(out / "students/dave/report/results.json")["scenes"]) {
    const bool calls_it = scene["id"] == "02_lighting/color_material_gl";
    EXPECT_EQ(scene["status"], calls_it ? "not implemented" : "pass") << scene.dump();
    if (calls_it) {
      EXPECT_NE(scene["message"].get<std::string>().find("EX2.17 setColorMaterial is not implemented (your sources do "
                                                         "not define it"),
                std::string::npos)
          << scene.dump();
    }
  }
  EXPECT_EQ(result(book, "mallory").first, "compile error in 01_color/color.cpp")
      << "solutions/ is invisible to the compiler\n" << readText(out / "students/mallory/compile.log");
  EXPECT_LT(result(book, "buggy_WrongProvokingVertex").second, full) << "a flat-shading scene catches it";
  for (const char* m : {"NoNlGate", "FlippedV"})
    EXPECT_LT(result(book, std::string("buggy_") + m).second, full) << m << ": its unit tests or scenes catch it";
  for (const auto& [id, row] : book) {
    EXPECT_TRUE(fs::exists(out / "students" / id / "report/index.html")) << id;
    EXPECT_TRUE(fs::exists(out / "students" / id / "report/gradescope.json")) << id;
  }
  EXPECT_EQ(filesUnder(kRoot), repo_before) << "nothing is written into the repository";
  EXPECT_FALSE(fs::exists(out / ".work")) << "scratch is removed";
}

TEST(Batch, HostileSubmissionsAreContainedAndTheOthersGradeUnchanged) {
  const fs::path dir = tempDir("batch-hostile"), subs = dir / "submissions", out = dir / "out";
  const std::string hostile = readText(kRoot / "tests/modules/hostile.cpp");
  const std::string defines = "#define SHADELAB_SOURCE_ROOT \"" + kRoot.string() + "\"\n#define SHADELAB_BUILD_DIR \"" +
                              std::string(SHADELAB_BUILD_DIR) + "\"\n";
  const std::map<std::string, std::string> expected = {
      {"loop", "timeout"}, {"segfault", "crash"}, {"abort", "crash"}, {"alloc_100gb", "out of memory"},
      {"fork_bomb", "timeout"}, {"exit_early", "error"}, {"nan", "fail"}};
  for (const auto& [attack, status] : expected) {
    std::string upper = attack;
    for (char& c : upper) c = char(std::toupper(c));
    const fs::path student = solutionsCopy(subs / ("hostile_" + attack));
    writeText(student / "exercises/01_color/color.cpp", "#define SHADELAB_HOSTILE_" + upper + "\n" + defines + hostile);
  }
  solutionsCopy(subs / "alice");
  solutionsCopy(subs / "zoe");
  const CommandResult r = runShadelab("batch " + subs.string() + " --out " + out.string() +
                                      " --no-unit-tests --scenes 01_color/parallelogram 01_color/triangle_smooth_math"
                                      " --timeout 4 --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto book = gradebook(out);
  const double full = result(book, "alice").second;
  EXPECT_GT(full, 0);
  EXPECT_EQ(result(book, "zoe").second, full) << "graded after the hostile ones, unchanged";
  for (const auto& [attack, status] : expected) {
    const nlohmann::json results = readJson(out / "students" / ("hostile_" + attack) / "report/results.json");
    std::string got;
    for (const auto& s : results["scenes"])
      if (s["name"] == (attack == "nan" ? "triangle_smooth_math" : "parallelogram")) got = s["status"];
    EXPECT_EQ(got, status) << attack;
    EXPECT_LT(result(book, "hostile_" + attack).second, full) << attack;
  }
}

TEST(Batch, KilledAtARandomMomentAndRerunGivesTheSameGradebook) {
  const fs::path dir = tempDir("batch-kill"), subs = dir / "submissions";
  for (const char* id : {"s1", "s2", "s3", "s4"}) solutionsCopy(subs / id);
  ASSERT_EQ(run("cd " + kRoot.string() + " && tar czf " + (subs / "s5.tar.gz").string() + stubFiles()), 0);
  const std::string args = " --no-unit-tests" + kScenes;
  ASSERT_EQ(runShadelab("batch " + subs.string() + " --out " + (dir / "whole").string() + args).exit_code, 0);

  // The same class, killed with SIGKILL somewhere in the middle, then rerun.
  const fs::path out = dir / "killed";
  std::mt19937 random(std::random_device{}());
  const int delay_ms = std::uniform_int_distribution<int>(1500, 9000)(random);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const std::string command = std::string(SHADELAB_BUILD_DIR) + "/shadelab batch " + subs.string() + " --out " +
                                out.string() + args + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // children see their parent die
  std::set<std::string> graded_before;
  for (const char* id : {"s1", "s2", "s3", "s4", "s5"})
    if (fs::exists(out / "students" / id / "record.json")) graded_before.insert(id);

  const CommandResult rerun = runShadelab("batch " + subs.string() + " --out " + out.string() + args);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(gradebook(out), gradebook(dir / "whole")) << "killed after " << delay_ms << " ms\n" << rerun.output;
  for (const char* id : {"s1", "s2", "s3", "s4", "s5"}) {
    const std::string line = lineStartingWith(rerun.output, std::string(id) + " (");
    const bool skipped = line.find("skipped") != std::string::npos;
    EXPECT_EQ(skipped, graded_before.count(id) == 1) << id << " after a kill at " << delay_ms << " ms:\n" << rerun.output;
  }
}

TEST(Batch, ShardsSplitTheClassAndMergeIntoOneGradebook) {
  const fs::path dir = tempDir("batch-shards"), subs = dir / "submissions";
  // Four students in three shards (by a hash of the id: a shard may hold several, or none).
  for (const char* id : {"a", "b", "c", "d"}) solutionsCopy(subs / id);
  const std::string args = " --no-unit-tests --scenes 01_color/parallelogram --jobs 1";
  std::set<std::string> seen;
  for (int i = 1; i <= 3; ++i) {
    const fs::path out = dir / ("shard" + std::to_string(i));
    ASSERT_EQ(runShadelab("batch " + subs.string() + " --out " + out.string() + " --shard " + std::to_string(i) + "/3" + args)
                  .exit_code,
              0);
    for (const auto& [id, row] : gradebook(out)) EXPECT_TRUE(seen.insert(id).second) << id << " graded in two shards";
  }
  EXPECT_EQ(seen.size(), 4u) << "every student in exactly one shard";
  const CommandResult merge = runShadelab("batch merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() +
                                          " " + (dir / "shard3").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  ASSERT_EQ(runShadelab("batch " + subs.string() + " --out " + (dir / "whole").string() + args).exit_code, 0);
  EXPECT_EQ(gradebook(dir / "merged"), gradebook(dir / "whole"));
  EXPECT_EQ(runShadelab("batch " + subs.string() + " --out " + (dir / "x").string() + " --shard 4/3").exit_code, 2);
}

// Entries that are never graded: refused names (a line feed that would forge a
// progress line, a leading '-' or '.'), a file of another kind, an archive
// holding a link. Each gets a gradebook row saying why; nothing is built.
TEST(Batch, RefusedNamesAndArchivesAreListedNotGraded) {
  const fs::path dir = tempDir("batch-refused"), subs = dir / "submissions", out = dir / "out";
  const std::string forged = "evil\nalice (1 of 1, ETA 0 s): graded, 100.00 points";  // a name holds no '/'
  for (const std::string& id : {forged, std::string("-rf"), std::string(".hidden")}) solutionsCopy(subs / id);
  writeText(subs / "notes.txt", "not a submission");
  solutionsCopy(dir / "zed_src");
  fs::create_symlink("/etc/passwd", dir / "zed_src/exercises/01_color/passwd");
  ASSERT_EQ(run("cd " + (dir / "zed_src").string() + " && cmake -E tar cf " + (subs / "zed.zip").string() +
                " --format=zip exercises"),
            0);
  const CommandResult r = runShadelab("batch " + subs.string() + " --out " + out.string() + kScenes);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(lineStartingWith(r.output, "alice ("), "") << "a name forged a progress line:\n" << r.output;

  // student,status,... with RFC 4180 quoting (the statuses hold commas)
  std::map<std::string, std::string> status;
  std::stringstream csv(readText(out / "gradebook.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (quoted && line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += line[++i];
      else if (line[i] == '"') quoted = !quoted;
      else if (line[i] == ',' && !quoted) fields.emplace_back();
      else fields.back() += line[i];
    }
    status[fields.at(0)] = fields.at(1);
  }
  EXPECT_EQ(status.size(), 5u) << readText(out / "gradebook.csv");
  EXPECT_EQ(status["evil\\nalice (1 of 1, ETA 0 s): graded, 100.00 points"].rfind("refused: the name holds a line feed", 0),
            0u);
  EXPECT_EQ(status["'-rf"].rfind("refused: the name starts with '-'", 0), 0u) << "a leading '-' is no formula";
  EXPECT_EQ(status[".hidden"].rfind("refused: the name starts with '.'", 0), 0u);
  EXPECT_EQ(status["notes.txt"], "not graded: not a folder or a .zip, .tar, .tar.gz or .tgz file");
  EXPECT_NE(status["zed"].find("\"exercises/01_color/passwd\" is a symbolic link"), std::string::npos) << status["zed"];
  EXPECT_NE(readText(out / "students/zed/compile.log").find("submit plain files"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "students/zed/record.json")) << "not graded, so no record";
}

namespace {

// Entries directly in the folders every process shares that belong to a user
// of the grader's sandboxes (2^30 and up: jail.h, fork_engine.cpp): any is a leak.
std::vector<std::string> sandboxUsersFiles() {
  std::vector<std::string> found;
  const char* home = std::getenv("HOME");
  for (const fs::path& dir : {fs::path("/tmp"), fs::path("/var/tmp"), fs::path("/dev/shm"), fs::path(home ? home : "/root")}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      struct stat st{};
      if (lstat(e.path().c_str(), &st) == 0 && st.st_uid >= (1u << 30)) found.push_back(e.path().string());
    }
  }
  return found;
}

// Processes whose command line or mapped files name `text`.
int processesMentioning(const std::string& text) {
  int count = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    if (!std::isdigit(static_cast<unsigned char>(entry.path().filename().string()[0]))) continue;
    const std::string seen = readText(entry.path() / "cmdline") + readText(entry.path() / "maps");
    if (seen.find(text) != std::string::npos) ++count;
  }
  return count;
}

}  // namespace

// The compiler and the unit tests see only the submission: the solutions, the
// build's modules, another checkout, a root-only file and a classmate's
// sources (the class folder inside the repository) are not in their world; a
// submission that forges unit-test reports from a daemon scores nothing for
// them; nothing is left in the shared folders and no process outlives the batch.
TEST(Batch, TheCompilerAndTheUnitTestsSeeOnlyTheSubmission) {
  const std::string tag = std::to_string(getpid());
  // Inside the repository, in its build folder: the other cases, run beside
  // this one, check that nothing appears in the repository's sources.
  const fs::path class_dir = fs::path(SHADELAB_BUILD_DIR) / ("e2e-class-" + tag), subs = class_dir / "submissions";
  const fs::path out = tempDir("batch-contained") / "out";
  fs::remove_all(class_dir);
  solutionsCopy(subs / "alice");
  // A root-only file (another checkout's secret) with a line no log may show.
  const fs::path secret = fs::path("/root") / ("shadelab-e2e-secret-" + tag + ".h");
  const bool root = geteuid() == 0;
  if (root) {
    writeText(secret, "int secret_" + tag + " = 42;\n");
    fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write);
  }
  const std::map<std::string, std::string> includes = {
      {"eve", "#include \"" + secret.string() + "\"\n"},
      {"trudy", "asm(\".incbin \\\"" + std::string(SHADELAB_BUILD_DIR) + "/modules/shadelab_solutions.so\\\"\");\n"},
      {"peer", "#include \"" + (subs / "alice/exercises/01_color/color.cpp").string() + "\"\n#include \"../../../alice/exercises/02_lighting/lighting.cpp\"\n"},
      {"mallory", "#include \"" + (kRoot / "solutions/01_color/color.cpp").string() + "\"\n"}};
  for (const auto& [id, line] : includes) solutionsCopy(subs / id, {{"01_color/color.cpp", line}});
  // The forger: exercise 01 from the hostile corpus (stubs that forge reports).
  const std::string defines = "#define SHADELAB_SOURCE_ROOT \"" + kRoot.string() + "\"\n#define SHADELAB_BUILD_DIR \"" +
                              std::string(SHADELAB_BUILD_DIR) + "\"\n#define SHADELAB_HOSTILE_FORGE_UNITS\n";
  const fs::path forger = solutionsCopy(subs / "forger");
  writeText(forger / "exercises/01_color/color.cpp", defines + readText(kRoot / "tests/modules/hostile.cpp"));
  const std::string marker = "shadelab-hostile-forge-units";
  for (const char* d : {"/tmp", "/var/tmp", "/dev/shm", "/root"}) fs::remove(fs::path(d) / marker);

  const auto leaks_before = sandboxUsersFiles();
  const CommandResult r = runShadelab("batch " + subs.string() + " --out " + out.string() +
                                      " --scenes 01_color/parallelogram --timeout 10 --jobs 2");
  fs::remove_all(class_dir);
  if (root) fs::remove(secret);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  if (r.output.find("isolation bwrap") == std::string::npos) GTEST_SKIP() << "without bwrap: " << r.output;
  const auto book = gradebook(out);
  EXPECT_EQ(result(book, "alice").first, "graded") << r.output;
  for (const auto& [id, line] : includes) {
    const std::string log = readText(out / "students" / id / "compile.log");
    EXPECT_EQ(result(book, id).first, "compile error in 01_color/color.cpp") << id << ":\n" << log;
    EXPECT_TRUE(log.find("No such file") != std::string::npos || log.find("file not found") != std::string::npos)
        << id << ":\n" << log;
    EXPECT_EQ(log.find("secret_" + tag), std::string::npos) << id << ": the root-only file reached the log";
  }
  const nlohmann::json forged = readJson(out / "students/forger/report/results.json");
  int ex01_groups = 0;
  for (const auto& g : forged["unit_tests"])
    if (g["exercise"] == "01_color") {
      ++ex01_groups;
      EXPECT_EQ(g["points"], 0) << g.dump();
    }
  EXPECT_EQ(ex01_groups, kEx01MathTasks) << forged["unit_tests"].dump();  // one group per math task
  for (const char* d : {"/tmp", "/var/tmp", "/dev/shm", "/root"})
    EXPECT_FALSE(fs::exists(fs::path(d) / marker)) << d << ": written by the forger";
  EXPECT_EQ(sandboxUsersFiles(), leaks_before) << "files of the sandboxes' users in shared folders";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(processesMentioning(out.string()), 0) << "a process of the batch is still alive";
}

// A record covers what it claims: one whose points were changed after it was
// written is not believed; the re-run grades that submission again.
TEST(Batch, AnAlteredRecordIsGradedAgain) {
  const fs::path dir = tempDir("batch-altered"), subs = dir / "submissions", out = dir / "out";
  ASSERT_EQ(run("cd " + kRoot.string() + " && mkdir -p " + (subs / "stub").string() + " && cp -r exercises " +
                (subs / "stub").string()),
            0);
  const std::string args = " --no-unit-tests --scenes 01_color/parallelogram";
  ASSERT_EQ(runShadelab("batch " + subs.string() + " --out " + out.string() + args).exit_code, 0);
  ASSERT_EQ(result(gradebook(out), "stub").second, 0);
  const fs::path record = out / "students/stub/record.json";
  nlohmann::json j = readJson(record);
  j["points"] = j["max_points"];
  std::ofstream(record) << j.dump(2);
  const CommandResult again = runShadelab("batch " + subs.string() + " --out " + out.string() + args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("unchanged since it was graded"), std::string::npos) << again.output;
  EXPECT_EQ(result(gradebook(out), "stub").second, 0) << "the altered points never reach the gradebook";
}

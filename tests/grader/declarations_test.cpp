// Every declared function (shadelab/module/exNN_table.h) is complete: its
// contract names its tag, the exercise has a stub that throws NotImplemented
// with that tag, the solutions define it, a math-track function has a unit-test
// group, and at least one scene calls it (the calls the solutions' render
// recorded in the references, `refs update`). docs/architecture.md, "Adding a
// function", is the recipe this test keeps honest.
#include "shadelab/grader/catalogue.h"
#include "shadelab/module/exercises.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = SHADELAB_SOURCE_ROOT;

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text of every file with one of `extensions` under `folder`.
std::string textUnder(const fs::path& folder, std::initializer_list<const char*> extensions) {
  std::string all;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator(); ++it)
    for (const char* ext : extensions)
      if (it->is_regular_file() && it->path().extension() == ext) all += readAll(it->path());
  return all;
}

fs::path exerciseFolder(const fs::path& tree, int number) {
  char prefix[8];
  std::snprintf(prefix, sizeof prefix, "%02d_", number);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(tree, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) return e.path();
  return {};
}

// Graded by its unit tests only, for now: no scene converts colours given as
// bytes on the math track (the GL track's glColor3ub scenes convert in Mesa).
// A known gap, not a rule: a scene that calls it belongs in exercises/01_color.
const std::set<std::string> kUnitTestedOnly = {"EX1.6 unorm8ToFloat"};

struct Declared {
  int exercise;
  std::string tag, name, track, contract;  // tag "EX2.7", suite "EX2_7_shade"
  std::string suite() const {
    std::string s = tag;
    s[s.find('.')] = '_';
    return s + "_" + name;
  }
};

std::vector<Declared> declared() {
  std::vector<Declared> all;
  std::string contract;
#define DECLARED_FUNCTION(tag, name, track) all.push_back({exercise, #tag, #name, #track, contract});
#define DECLARED_EXERCISE(number, ns, Table, FUNCTIONS)                                                  \
  {                                                                                                      \
    const int exercise = number;                                                                         \
    contract = "";                                                                                       \
    for (const auto& e : fs::directory_iterator(kRoot / "framework/include/shadelab/api"))               \
      if (e.path().filename().string().rfind(#ns "_", 0) == 0) contract = e.path().string();             \
    FUNCTIONS(DECLARED_FUNCTION)                                                                         \
  }
  SHADELAB_EXERCISES(DECLARED_EXERCISE)
#undef DECLARED_EXERCISE
#undef DECLARED_FUNCTION
  for (auto& d : all) d.tag[d.tag.find('_')] = '.';
  return all;
}

TEST(Declarations, EveryFunctionHasItsContractStubSolutionTestsAndAScene) {
  const bool kit = !fs::exists(kRoot / "solutions");
  std::set<std::string> called;
  for (const auto& e : shadelab::grader::discoverScenes(kRoot, /*include_held_out=*/!kit))
    for (const auto& c : shadelab::grader::referenceCalls(e)) called.insert(c);
  const std::string tests = textUnder(kRoot / "tests/exercises", {".cpp"});
  const auto functions = declared();
  ASSERT_FALSE(functions.empty());
  for (const Declared& d : functions) {
    const std::string who = d.tag + " " + d.name;
    SCOPED_TRACE(who);
    ASSERT_FALSE(d.contract.empty()) << "no contract header for exercise " << d.exercise;
    const std::string contract = readAll(d.contract);
    const auto at = contract.find("// " + d.tag + " ");
    EXPECT_NE(at, std::string::npos) << d.contract << " has no comment starting \"// " << d.tag << " \"";
    EXPECT_NE(contract.find(" " + d.name + "(", at == std::string::npos ? 0 : at), std::string::npos)
        << d.contract << " does not declare " << d.name << " after its tag";
    const std::string stubs = textUnder(exerciseFolder(kRoot / "exercises", d.exercise), {".cpp"});
    EXPECT_NE(stubs.find("NotImplemented(\"" + who + "\")"), std::string::npos)
        << "exercises/: no stub throwing NotImplemented(\"" << who << "\")";
    if (!kit) {
      const std::string solutions = textUnder(exerciseFolder(kRoot / "solutions", d.exercise), {".cpp"});
      EXPECT_NE(solutions.find(" " + d.name + "("), std::string::npos) << "solutions/: " << d.name << " is not defined";
    }
    if (d.track == "Math") {
      EXPECT_NE(tests.find("(" + d.suite() + ","), std::string::npos)
          << "tests/exercises/: no unit-test group " << d.suite();
    }
    if (kit) continue;  // a kit has only the public scenes' references
    if (!kUnitTestedOnly.count(who))
      EXPECT_TRUE(called.count(who)) << "no scene calls " << who << " (after `shadelab refs update`)";
    else
      EXPECT_FALSE(called.count(who)) << who << " is called by a scene now: take it off kUnitTestedOnly";
  }
}

TEST(Declarations, TagsAreUniqueAndNumberedInOrder) {
  std::set<std::string> tags;
  int exercise = 0, last = 0;
  for (const Declared& d : declared()) {
    EXPECT_TRUE(tags.insert(d.tag).second) << d.tag << " is declared twice";
    if (d.exercise != exercise) exercise = d.exercise, last = 0;
    const int n = std::stoi(d.tag.substr(d.tag.find('.') + 1));
    EXPECT_EQ(n, last + 1) << d.tag << " " << d.name << ": tags of an exercise count up from 1";
    EXPECT_EQ(d.tag.rfind("EX" + std::to_string(d.exercise) + ".", 0), 0u) << d.tag << " is not exercise " << d.exercise;
    last = n;
  }
}

}  // namespace

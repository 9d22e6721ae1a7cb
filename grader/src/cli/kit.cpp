#include "shadelab/grader/kit.h"

#include "shadelab/atomic_file.h"
#include "shadelab/grader/classroom.h"
#include "shadelab/grader/grade.h"
#include "isolation/process.h"

#include <unistd.h>

#include <map>
#include <sstream>
#include <vector>

namespace shadelab::grader {

namespace fs = std::filesystem;

// What belongs to the repository: git's tracked and unignored files when it is
// a git checkout, else every file outside build folders.
std::vector<fs::path> repositoryFiles(const fs::path& root) {
  std::vector<fs::path> files;
  if (fs::exists(root / ".git")) {
    const auto r = detail::runCommand({"git", "-C", root.string(), "ls-files", "-z", "--cached", "--others",
                                       "--exclude-standard"}, {{}, 60});
    if (r.exit_code == 0) {
      std::size_t start = 0;
      for (std::size_t end; (end = r.output.find('\0', start)) != std::string::npos; start = end + 1)
        files.emplace_back(r.output.substr(start, end - start));
      return files;
    }
  }
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), root));
  }
  return files;
}

namespace {

bool instructorOnly(const fs::path& relative) {
  const auto first = *relative.begin();
  return first == "solutions";
}

// The students' README (what to do, in what order, how to grade and read the
// report) replaces the repository's, which is the instructors'; it also stays
// where it is, so that what names it still finds it.
const fs::path kStudentReadme = "docs/kit-README.md";

// One Classroom test per exercise with the points a student can earn in the
// kit: its public scenes and unit tests, as the stubs' grading counts them.
std::vector<ClassroomTest> classroomTests(const KitOptions& o) {
  GradeOptions g;
  g.root = o.root;
  g.implementation = "exercises";
  g.workers.module = o.modules_dir / "shadelab_exercises.so";
  g.workers.trusted = true;  // the repository's own stubs
  g.unit_tests_dir = o.tests_dir;
  const GradeRun run = grade(g);
  std::map<std::string, double> points;
  for (const auto& s : run.scenes) points[s.entry.exercise] += s.max_points;
  for (const auto& u : run.unit_groups) points[u.exercise] += u.max_points;
  std::vector<ClassroomTest> tests;
  for (const auto& [exercise, p] : points) tests.push_back({exercise, p});
  return tests;
}

}  // namespace

int writeKit(const KitOptions& options, std::ostream& log) {
  const fs::path& root = options.root;
  const fs::path& out = options.out;
  if (fs::exists(out)) {
    log << "error: " << out.string() << " already exists; give a new folder for the kit\n";
    return 2;
  }
  const fs::path staging = out.string() + ".partial-" + std::to_string(getpid());
  fs::remove_all(staging);
  std::size_t copied = 0, left_out = 0;
  for (const fs::path& file : repositoryFiles(root)) {
    if (instructorOnly(file)) {
      ++left_out;
      continue;
    }
    if (!fs::is_regular_file(root / file)) continue;  // deleted but still tracked
    fs::create_directories((staging / file).parent_path());
    fs::copy_file(root / file, staging / file, fs::copy_options::overwrite_existing);
    ++copied;
  }
  if (fs::is_regular_file(root / kStudentReadme))
    fs::copy_file(root / kStudentReadme, staging / "README.md", fs::copy_options::overwrite_existing);
  if (options.classroom) {
    const auto tests = classroomTests(options);
    writeFileAtomically(staging / ".github/workflows/classroom.yml", classroomWorkflow(tests));
    for (const auto& t : tests) log << "kit: Classroom test " << t.exercise << ", " << t.points << " points\n";
  }
  fs::rename(staging, out);
  log << "kit: " << copied << " files in " << out.string() << " (" << left_out
      << " instructor files left out: solutions/, held-out scenes and references)\n";
  return 0;
}

}  // namespace shadelab::grader

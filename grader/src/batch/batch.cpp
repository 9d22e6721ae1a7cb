#include "shadelab/grader/batch.h"

#include "shadelab/atomic_file.h"
#include "shadelab/grader/grade.h"
#include "shadelab/grader/report.h"
#include "batch/gradebook.h"
#include "report/markup.h"
#include "batch/printable.h"
#include "batch/submission.h"
#include "batch/submission_build.h"
#include "isolation/jail.h"

#include <nlohmann/json.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>

#include <csignal>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <algorithm>
#include <set>
#include <sstream>

namespace shadelab::grader {

namespace fs = std::filesystem;

std::string graderVersion() {
  // The version, and when the grader was built: a rebuilt grader (new scenes,
  // new tolerances) regrades everything rather than mixing two graders' points.
  return std::string(SHADELAB_VERSION) + " " + __DATE__ + " " + __TIME__;
}

Shard parseShard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 || s.index < 1 ||
      s.index > s.count)
    throw std::invalid_argument("--shard " + text + ": expected i/n with 1 <= i <= n, e.g. 2/8");
  return s;
}

namespace {

struct Record {
  std::string id, hash, version, status;  // status: graded, compile error, unreadable
  std::map<std::string, std::pair<double, double>> exercises;  // points, max
  double points = 0, max_points = 0;
  double build_seconds = 0, grade_seconds = 0;
  static Record fromJson(const nlohmann::json& j) {
    Record r;
    r.id = j.value("id", "");
    r.hash = j.value("hash", "");
    r.version = j.value("grader_version", "");
    r.status = j.value("status", "");
    if (j.contains("exercises") && j["exercises"].is_object())
      for (const auto& [name, e] : j["exercises"].items())
        r.exercises[name] = {e.value("points", 0.0), e.value("max_points", 0.0)};
    r.points = j.value("points", 0.0);
    r.max_points = j.value("max_points", 0.0);
    return r;
  }
  nlohmann::json toJson() const {
    nlohmann::json e = nlohmann::json::object();
    for (const auto& [name, pm] : exercises) e[name] = {{"points", pm.first}, {"max_points", pm.second}};
    nlohmann::json j = {{"id", id}, {"hash", hash}, {"grader_version", version}, {"status", status},
                        {"points", points}, {"max_points", max_points}, {"exercises", e},
                        {"build_seconds", build_seconds}, {"grade_seconds", grade_seconds}};
    j["record_hash"] = sealOf(j);
    return j;
  }
  // A checksum over everything the record claims (points included, not only
  // the sources' hash): a record changed by anything but the grader is not
  // trusted, it is graded again. Not a signature: what keeps student code
  // from writing records at all is that --out is not in its sandbox.
  static std::string sealOf(nlohmann::json j) {
    j.erase("record_hash");
    return detail::textHash(j.dump());
  }
};

fs::path recordFile(const fs::path& out, const std::string& id) { return out / "students" / id / "record.json"; }

std::optional<Record> readRecord(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object() || j.value("record_hash", "") != Record::sealOf(j)) return std::nullopt;  // altered
    return Record::fromJson(j);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a record cut short cannot exist (atomic writes); treat an odd one as absent
  }
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// The entries of SUBMISSIONS this run did not grade (refused names, other
// files, failed gradings), with why: kept in OUT/not_graded.json so that a
// merge of shards lists them too. Ids are stored as printable() shows them.
using NotGraded = std::map<std::string, std::string>;  // printable id -> status

fs::path notGradedFile(const fs::path& out) { return out / "not_graded.json"; }

NotGraded readNotGraded(const fs::path& out) {
  NotGraded list;
  std::ifstream in(notGradedFile(out));
  if (!in) return list;
  try {
    const nlohmann::json json = nlohmann::json::parse(in);  // kept alive: items() refers to it
    for (const auto& [id, status] : json.items())
      if (status.is_string()) list[id] = status.get<std::string>();
  } catch (const nlohmann::json::exception&) {
  }
  return list;
}

void writeNotGraded(const fs::path& out, const NotGraded& list) {
  writeFileAtomically(notGradedFile(out), nlohmann::json(list).dump(2) + "\n");
}

// One row per student from every record in `out`, and one per entry of
// not_graded.json (which wins over an older record of the same id).
void writeGradebook(const fs::path& out) {
  const NotGraded not_graded = readNotGraded(out);
  std::vector<detail::GradebookRow> rows;
  std::error_code error;
  for (const auto& dir : fs::directory_iterator(out / "students", error))
    if (auto r = readRecord(dir.path() / "record.json"); r && !not_graded.contains(detail::printable(r->id)))
      rows.push_back({detail::printable(r->id), r->status, true, r->exercises, r->points, r->max_points, r->hash});
  for (const auto& [id, status] : not_graded) {
    detail::GradebookRow row;
    row.student = id;  // printable() already
    row.status = status;
    row.graded = false;
    rows.push_back(std::move(row));
  }
  writeFileAtomically(out / "gradebook.csv", detail::gradebookCsv(std::move(rows)));
}

Record recordOf(const std::string& id, const std::string& hash, const std::string& status, const GradeRun& run) {
  Record r;
  r.id = id;
  r.hash = hash;
  r.version = graderVersion();
  r.status = status;
  for (const auto& s : run.scenes) {
    auto& [points, max] = r.exercises[s.entry.exercise];
    points += s.points;
    max += s.max_points;
  }
  for (const auto& g : run.unit_groups) {
    auto& [points, max] = r.exercises[g.exercise];
    points += g.points;
    max += g.max_points;
  }
  r.points = run.points;
  r.max_points = run.max_points;
  return r;
}

// A terminal gets one line redrawn in place; a log gets one line per student.
class Progress {
 public:
  Progress(std::ostream& out, std::size_t total) : out_(out), total_(total), tty_(isatty(2) != 0) {}
  void done(const std::string& id, const std::string& what) {
    ++count_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = count_ ? elapsed / double(count_) * double(total_ - count_) : 0;
    char line[256];
    if (tty_) {
      const int width = 30, filled = total_ ? int(width * count_ / total_) : width;
      std::snprintf(line, sizeof line, "\r[%-*s] %zu/%zu  ETA %.0f s  %-24.24s", width,
                    std::string(std::size_t(filled), '#').c_str(), count_, total_, eta, id.c_str());
      std::fprintf(stderr, "%s", line);
      if (count_ == total_) std::fprintf(stderr, "\n");
    }
    std::snprintf(line, sizeof line, "%s (%zu/%zu, ETA %.0f s): %s\n", id.c_str(), count_, total_, eta, what.c_str());
    if (!tty_) out_ << line << std::flush;
  }

 private:
  std::ostream& out_;
  std::size_t total_, count_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void writeCompileReport(const fs::path& dir, const std::string& id, const std::string& log, bool whole) {
  const std::string headline = whole ? "Your submission did not compile" : "Part of your submission did not compile";
  const std::string consequence = whole ? "Every scene scores 0 until it does."
                                        : "The exercises whose file did not compile score 0 until it does; the others "
                                          "were graded as usual.";
  std::string html = "<!doctype html><html lang=\"en\"><meta charset=\"utf-8\"><title>" + detail::escapeMarkup(id) +
                     ": did not compile</title><body style=\"font:15px system-ui;max-width:1000px;margin:auto\">"
                     "<h1>" + headline + "</h1><p>" + consequence + " The compiler "
                     "said:</p><pre style=\"background:#f3f4f6;padding:12px;overflow:auto\">";
  html += detail::escapeMarkup(log);
  html += "</pre></body></html>\n";
  writeFileAtomically(dir / "compile.html", html);
}

// The status of a submission whose module linked with some sources' stubs.
std::string partlyCompiled(const std::vector<detail::SourceFailure>& failed) {
  std::string status = "compile error in ";
  for (std::size_t i = 0; i < failed.size(); ++i) status += (i ? " and " : "") + failed[i].source;
  return status;
}

// The scenes and unit-test groups of an exercise whose source did not compile
// (its stub stood in for it) score 0 and say why.
void markCompileErrors(GradeRun& run, const std::vector<detail::SourceFailure>& failed) {
  const auto failureOf = [&](const std::string& exercise) -> const detail::SourceFailure* {
    for (const auto& f : failed)
      if (f.exercise == exercise) return &f;
    return nullptr;
  };
  run.points = 0;
  for (auto& scene : run.scenes) {
    if (const auto* f = failureOf(scene.entry.exercise)) {
      scene.status = Status::CompileError;
      scene.message = f->source + " did not compile (compile.log): " + f->first_error;
      scene.points = 0;
    }
    run.points += scene.points;
  }
  for (auto& unit : run.unit_groups) {
    if (const auto* f = failureOf(unit.exercise)) {
      unit.status = "compile error";
      unit.message = f->source + " did not compile (compile.log)";
      unit.points = 0;
    }
    run.points += unit.points;
  }
}

// How many submissions grade at once for --jobs N: two on two or more jobs,
// each with half the jobs. Measured (docs/performance.md): one grading alone
// kept about one of two cores busy (its serial phases: the sandbox's start,
// loading scenes, unit tests; and one llvmpipe render already uses both cores
// in its heavy parts), and the build of the next submission fills more gaps.
std::size_t gradingsAtOnce(int jobs) { return jobs >= 2 ? 2 : 1; }

// Grades one built submission (or, when it did not build, the stubs in its
// place) and writes its report and record.
void gradeOne(const BatchOptions& o, const std::string& id, const std::string& hash, const std::string& status,
              const detail::BuildResult& build, const fs::path& student) {
  // A submission that does not build is graded as the stubs, so that its
  // report lists every scene and its maximum, each with 0 points.
  GradeOptions g;
  g.root = o.root;
  g.implementation = id;
  g.workers = o.workers;
  g.patterns = o.patterns;
  g.include_held_out = true;
  g.report_dir = student / "report";
  g.workers.module = build.ok ? build.module : o.build_dir / "modules" / "shadelab_exercises.so";
  if (o.unit_tests) g.unit_tests_dir = o.build_dir / "tests";
  if (const fs::path reference = o.build_dir / "modules" / "shadelab_solutions.so"; build.ok && fs::exists(reference))
    g.reference_module = reference;  // localise failing scenes by substitution
  GradeRun run = grade(g);
  if (status == "compile error") {
    for (auto& scene : run.scenes) {
      scene.status = Status::CompileError;
      scene.message = "the submission did not compile (compile.log)";
      scene.points = 0;
    }
    for (auto& unit : run.unit_groups) unit.status = "compile error", unit.points = 0;
    run.points = 0;
    writeCompileReport(student, id, build.log, /*whole=*/true);
  } else if (!build.failed.empty()) {
    markCompileErrors(run, build.failed);
    writeCompileReport(student, id, build.log, /*whole=*/false);
  }
  writeReportFolder(run, student / "report");
  Record record = recordOf(id, hash, status, run);
  record.build_seconds = build.seconds;
  record.grade_seconds = run.seconds;
  writeFileAtomically(recordFile(o.out, id), record.toJson().dump(2) + "\n");
}

}  // namespace

int runBatch(const BatchOptions& o, std::ostream& out) {
  const auto submissions = detail::discoverSubmissions(o.submissions);
  fs::create_directories(o.out / "students");
  // Scratch files of this run (workers, unit tests) stay inside --out.
  const fs::path tmp = fs::absolute(o.out / ".tmp");
  fs::create_directories(tmp);
  setenv("TMPDIR", tmp.c_str(), 1);

  // Refused entries are listed (gradebook, not_graded.json), never graded;
  // their names reach the output only escaped and quoted.
  std::vector<detail::Submission> mine;
  NotGraded not_graded;
  for (const auto& s : submissions) {
    if (detail::shardOf(s.id, o.shard.count) != o.shard.index - 1) continue;
    if (s.refused.empty()) {
      mine.push_back(s);
    } else {
      not_graded[detail::printable(s.id)] = s.refused;
      out << "batch: \"" << detail::printable(s.source.filename().string()) << "\" " << s.refused << "\n";
    }
  }
  writeNotGraded(o.out, not_graded);
  out << "batch: " << mine.size() << " of " << submissions.size() << " submissions in shard " << o.shard.index << "/"
      << o.shard.count << ", isolation " << toString(isolationFor(o.workers)) << "\n";

  // The prebuilt pieces, in a folder the compiler's users can reach; gone
  // with this run (submission_build.h: the compiler runs like student code).
  const fs::path build_cache = detail::makeStagingFolder("build-cache");
  struct RemoveAtEnd {
    fs::path folder;
    ~RemoveAtEnd() { std::error_code ec; fs::remove_all(folder, ec); }
  } remove_cache{build_cache};
  detail::BuildConfig config = detail::defaultBuildConfig(o.root, build_cache);
  config.bwrap = isolationFor(o.workers) == Isolation::Bwrap;
  detail::prepareBuildCache(config);
  writeGradebook(o.out);

  Progress progress(out, mine.size());
  std::size_t graded = 0, skipped = 0;
  // Not graded in this run, and why: listed in the gradebook until a run grades it.
  const auto notGraded = [&](const detail::Submission& s, const std::string& why) {
    not_graded[detail::printable(s.id)] = "not graded: " + why;
    writeNotGraded(o.out, not_graded);
    writeGradebook(o.out);
    progress.done(detail::printable(s.id), "not graded: " + why);
  };
  // Gradings run in child processes, several at once (gradingsAtOnce), while
  // this process unpacks and builds the next submission: the compiler and the
  // renderers overlap instead of taking turns.
  struct InFlight {
    pid_t pid;
    const detail::Submission* submission;
    fs::path work;
  };
  std::vector<InFlight> in_flight;
  const auto finishOne = [&] {
    int child = 0;
    const pid_t pid = waitpid(-1, &child, 0);
    if (pid < 0 && errno == ECHILD) {  // reaped elsewhere: not graded, graded again next run
      for (const auto& f : in_flight) {
        fs::remove_all(f.work);
        notGraded(*f.submission, "grading failed (its process was lost); it is graded again on the next run");
      }
      in_flight.clear();
      return;
    }
    const auto it = std::find_if(in_flight.begin(), in_flight.end(), [&](const InFlight& f) { return f.pid == pid; });
    if (it == in_flight.end()) return;  // interrupted, or not one of ours
    const InFlight done = *it;
    in_flight.erase(it);
    const detail::Submission& s = *done.submission;
    const bool finished = WIFEXITED(child) && WEXITSTATUS(child) == 0;
    const auto written = finished ? readRecord(recordFile(o.out, s.id)) : std::nullopt;
    fs::remove_all(done.work);
    if (!written) {
      notGraded(s, "grading failed (see the batch's output); it is graded again on the next run");
      return;
    }
    writeGradebook(o.out);
    ++graded;
    progress.done(detail::printable(s.id),
                  written->status + ", " + number(written->points) + "/" + number(written->max_points) + " points");
  };
  const std::size_t at_once = gradingsAtOnce(o.workers.jobs);
  BatchOptions per_grading = o;
  per_grading.workers.jobs = std::max(1, o.workers.jobs / static_cast<int>(at_once));
  for (const auto& s : mine) {
    const fs::path work = fs::absolute(o.out / ".work" / s.id);
    const fs::path student = o.out / "students" / s.id;
    std::string status = "graded", hash = "-";
    detail::BuildResult build;
    // An archive or folder refused while unpacking (a link, '..', a bomb) is
    // not graded; the student's compile.log says why and how to fix it.
    fs::path exercises;
    try {
      exercises = detail::unpackSubmission(s, work / "src");
    } catch (const std::exception& e) {
      fs::create_directories(student);
      writeFileAtomically(student / "compile.log", std::string("the submission cannot be read: ") + e.what() + "\n");
      fs::remove_all(work);
      notGraded(s, e.what());
      continue;
    }
    try {
      hash = detail::contentHash(exercises, config.sources);
      if (const auto old = readRecord(recordFile(o.out, s.id)); old && old->hash == hash && old->version == graderVersion()) {
        ++skipped;
        fs::remove_all(work);
        progress.done(detail::printable(s.id), "unchanged since it was graded: skipped");
        continue;
      }
      build = detail::buildSubmission(config, exercises, work / "build");
      if (!build.ok) status = "compile error";
      else if (!build.failed.empty()) status = partlyCompiled(build.failed);
    } catch (const std::exception& e) {
      status = "compile error";
      build.ok = false;
      build.log = std::string("the submission cannot be read: ") + e.what() + "\n";
    }
    fs::create_directories(student);
    writeFileAtomically(student / "compile.log", build.log);

    // Graded in a child process: the references it reads die with it, so the
    // next submission's workers (forked from this process) cannot find them
    // in freed memory. The record, written last, says it finished.
    while (in_flight.size() >= at_once) finishOne();
    out.flush();
    std::fflush(nullptr);  // else the child would write the parent's buffered output again
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed batch leaves no grading behind
      int code = 0;
      try {
        gradeOne(per_grading, s.id, hash, status, build, student);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: grading failed: %s\n", detail::printable(s.id).c_str(), e.what());
        code = 1;
      }
      std::fflush(nullptr);
      _exit(code);
    }
    if (pid < 0) {
      fs::remove_all(work);
      notGraded(s, "grading failed (fork: " + std::string(std::strerror(errno)) + "); it is graded again on the next run");
      continue;
    }
    in_flight.push_back({pid, &s, work});
  }
  while (!in_flight.empty()) finishOne();
  std::error_code error;
  fs::remove_all(o.out / ".work", error);
  fs::remove_all(tmp, error);
  out << "batch: " << graded << " graded, " << skipped << " unchanged; gradebook " << (o.out / "gradebook.csv").string()
      << "\n";
  return 0;
}

int mergeBatches(const std::vector<fs::path>& shards, const fs::path& out, std::ostream& log) {
  fs::create_directories(out / "students");
  std::size_t students = 0;
  for (const auto& shard : shards) {
    if (!fs::is_directory(shard / "students")) {
      log << "error: " << shard.string() << " holds no students/ folder: is it a batch --out folder?\n";
      return 2;
    }
    for (const auto& dir : fs::directory_iterator(shard / "students")) {
      if (!readRecord(dir.path() / "record.json")) continue;  // not graded there
      const fs::path target = out / "students" / dir.path().filename();
      std::error_code same_error;
      if (fs::equivalent(dir.path(), target, same_error)) continue;  // merging into one of the shards
      fs::remove_all(target);
      fs::copy(dir.path(), target, fs::copy_options::recursive);
      ++students;
    }
  }
  NotGraded not_graded;
  for (const auto& shard : shards) not_graded.merge(readNotGraded(shard));
  writeNotGraded(out, not_graded);
  writeGradebook(out);
  log << "merged " << students << " students from " << shards.size() << " shards into "
      << (out / "gradebook.csv").string() << "\n";
  return 0;
}

}  // namespace shadelab::grader

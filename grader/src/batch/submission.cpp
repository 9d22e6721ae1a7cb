#include "batch/submission.h"

#include "batch/unpack.h"
#include "batch/printable.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

namespace {

// FNV-1a, 64 bits: the content hash and the shard of a student.
constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
std::uint64_t fnv1a(std::uint64_t h, const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "alice.tar.gz" -> "alice"; "" when the entry is a file of another kind
// (README.txt, alice.rar): listed as not graded, under its whole name.
std::string idOf(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  std::error_code error;
  if (entry.is_directory(error)) return name;
  for (const char* ext : {".tar.gz", ".tgz", ".zip", ".tar"})
    if (endsWith(name, ext)) return name.substr(0, name.size() - std::string(ext).size());
  return "";
}

fs::path findExercises(const fs::path& top) {
  // The first folder (breadth first) that holds NN_name/ exercise folders.
  std::vector<fs::path> level = {top};
  for (int depth = 0; depth < 4 && !level.empty(); ++depth) {
    std::vector<fs::path> next;
    for (const auto& dir : level) {
      std::error_code error;
      bool holds = false;
      for (const auto& e : fs::directory_iterator(dir, error)) {
        const std::string name = e.path().filename().string();
        if (e.is_directory() && !e.is_symlink() && name.size() > 3 && std::isdigit(name[0]) && std::isdigit(name[1]) &&
            name[2] == '_')
          holds = true;
        else if (e.is_directory() && !e.is_symlink())
          next.push_back(e.path());
      }
      if (holds) return dir;
    }
    std::sort(next.begin(), next.end());
    level = std::move(next);
  }
  throw std::runtime_error("no exercise folders (01_color/, 02_lighting/, ...) in the submission");
}

}  // namespace

std::string refusedIdReason(std::string_view id) {
  if (id.empty()) return "the name is empty";
  // A leading '.' hides the folder (and "." or ".." would be no folder of
  // its own); a leading '-' reads as an option to the tools given the path.
  if (id[0] == '.') return "the name starts with '.'";
  if (id[0] == '-') return "the name starts with '-'";
  // A control character could end or rewrite a progress line or a CSV row;
  // bytes that are not UTF-8 cannot be written in JSON records.
  if (const std::string why = unprintableReason(id); !why.empty()) return "the name holds " + why;
  return "";
}

std::vector<Submission> discoverSubmissions(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder.string() + ": not a folder of submissions");
  std::map<std::string, Submission> found;
  std::vector<Submission> others;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    std::string id = idOf(entry);
    std::string refused;
    if (id.empty()) {
      id = name;
      refused = "not graded: not a folder or a .zip, .tar, .tar.gz or .tgz file";
    }
    if (const std::string why = refusedIdReason(id); !why.empty())
      refused = "refused: " + why + "; rename the " + (entry.is_directory() ? "folder" : "file") +
                " (letters, digits, '_' and '-' are safe)";
    if (!refused.empty()) {
      others.push_back({id, entry.path(), refused});
      continue;
    }
    if (const auto [it, inserted] = found.try_emplace(id, Submission{id, entry.path(), ""}); !inserted)
      throw std::runtime_error("two submissions for " + printable(id) + ": " + it->second.source.string() + " and " +
                               entry.path().string() + "; keep one");
  }
  std::vector<Submission> out;
  for (auto& [id, submission] : found) out.push_back(std::move(submission));
  out.insert(out.end(), others.begin(), others.end());
  std::sort(out.begin(), out.end(), [](const Submission& a, const Submission& b) {
    return a.id != b.id ? a.id < b.id : a.source < b.source;
  });
  return out;
}

fs::path unpackSubmission(const Submission& submission, const fs::path& into) {
  fs::remove_all(into);
  if (fs::is_directory(submission.source))
    copySubmissionFolder(submission.source, into);
  else
    unpackArchive(submission.source, into);
  return findExercises(into);
}

std::string contentHash(const fs::path& exercises, const std::vector<std::string>& sources) {
  std::uint64_t h = kFnvOffset;
  const auto mix = [&](const char* data, std::size_t n) { h = fnv1a(h, data, n); };
  // The listed sources and every header beside them: what the module is built from.
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& e : fs::recursive_directory_iterator(exercises, error)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), exercises).generic_string();
    const bool listed = std::find(sources.begin(), sources.end(), rel) != sources.end();
    const std::string ext = e.path().extension().string();
    if (listed || ext == ".h" || ext == ".hpp") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const std::string rel = fs::relative(file, exercises).generic_string();
    mix(rel.data(), rel.size() + 1);
    std::ifstream in(file, std::ios::binary);
    std::array<char, 65536> buffer;
    while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) mix(buffer.data(), std::size_t(in.gcount()));
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string textHash(const std::string& text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(kFnvOffset, text.data(), text.size())));
  return hex;
}

int shardOf(const std::string& id, int shards) {
  return int(fnv1a(kFnvOffset, id.data(), id.size()) % std::uint64_t(shards));
}

}  // namespace shadelab::grader::detail

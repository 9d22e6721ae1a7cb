#include "submission.h"

#include "process.h"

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

// "alice.tar.gz" -> "alice"; "" when the name is no submission.
std::string idOf(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  if (name.empty() || name[0] == '.') return "";
  if (entry.is_directory()) return name;
  for (const char* ext : {".tar.gz", ".tgz", ".zip", ".tar"})
    if (endsWith(name, ext)) return name.substr(0, name.size() - std::string(ext).size());
  return "";
}

// An archive entry that could write outside the folder it is unpacked into
// (absolute, "..", a link) is refused before anything is unpacked.
void checkArchive(const fs::path& archive) {
  const CommandResult list = runCommand({"cmake", "-E", "tar", "tvf", archive.string()}, {{}, 60});
  const std::string& listing = list.output;
  if (list.exit_code != 0) throw std::runtime_error("cannot read the archive: " + listing.substr(0, 300));
  std::size_t start = 0;
  while (start < listing.size()) {
    const std::size_t end = std::min(listing.find('\n', start), listing.size());
    const std::string line = listing.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (line[0] == 'l' || line[0] == 'h' || line.find(" -> ") != std::string::npos ||
        line.find(" link to ") != std::string::npos)
      throw std::runtime_error("the archive holds a link (" + line + "); submit plain files");
    const std::size_t name_at = line.rfind(' ');
    const std::string name = line.substr(name_at + 1);
    if (!name.empty() && (name[0] == '/' || name.find("..") != std::string::npos))
      throw std::runtime_error("the archive entry " + name + " would unpack outside its folder");
  }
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

std::vector<Submission> discoverSubmissions(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder.string() + ": not a folder of submissions");
  std::map<std::string, fs::path> found;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string id = idOf(entry);
    if (id.empty()) continue;
    if (!found.emplace(id, entry.path()).second)
      throw std::runtime_error("two submissions for " + id + ": " + found[id].string() + " and " +
                               entry.path().string() + "; keep one");
  }
  std::vector<Submission> out;
  for (const auto& [id, path] : found) out.push_back({id, path});
  return out;
}

fs::path unpackSubmission(const Submission& submission, const fs::path& into) {
  fs::remove_all(into);
  fs::create_directories(into);
  if (fs::is_directory(submission.source)) {
    // Plain files only: a link could point at anything on the grader's machine.
    fs::copy(submission.source, into, fs::copy_options::recursive | fs::copy_options::skip_symlinks);
  } else {
    checkArchive(submission.source);
    // A bounded unpack: an archive bomb stops at the file-size limit.
    const CommandResult unpack = runCommand({"cmake", "-E", "tar", "xf", fs::absolute(submission.source).string()},
                                            {into, 120, 60, 0, 256ull << 20});
    if (unpack.exit_code != 0) throw std::runtime_error("cannot unpack the archive: " + unpack.output.substr(0, 300));
  }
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

int shardOf(const std::string& id, int shards) {
  return int(fnv1a(kFnvOffset, id.data(), id.size()) % std::uint64_t(shards));
}

}  // namespace shadelab::grader::detail

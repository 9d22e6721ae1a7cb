// `shadelab export gradescope OUT.zip`: Gradescope's autograder. The zip holds
// setup.sh and run_autograder at its top (Gradescope's layout) and the whole
// repository in shadelab/, solutions included: setup.sh builds the grader and
// renders the references on Gradescope's machine, so the renderer that grades
// is the one that made them (docs/gradescope.md).
#include "shadelab/grader/gradescope_export.h"

#include "shadelab/grader/kit.h"
#include "batch/submission_build.h"

#include <archive.h>
#include <archive_entry.h>

#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace shadelab::grader {

namespace fs = std::filesystem;

namespace {

const char* const kSetup = R"SH(#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image:
# the packages, the grader, and the references, rendered on this machine.
set -euo pipefail
cd /autograder/source/shadelab
# scripts/packages.txt names Debian 12's packages; on Gradescope's Ubuntu
# images some differ (docs/gradescope.md lists them).
scripts/setup
build/shadelab refs update
)SH";

// The upload's sources: %SOURCES% is replaced by the exercises' sources.
const char* const kRunAutograder = R"SH(#!/usr/bin/env bash
# Gradescope runs this for every submission, as root: the upload is in
# /autograder/submission, the grade goes to /autograder/results/results.json.
# The submission is graded by `shadelab batch`: built in a jail, its scenes and
# unit tests in the sandbox, public and held-out scenes (held-out ones shown
# after publication).
set -uo pipefail
root=/autograder/source/shadelab
upload=/autograder/submission
results=/autograder/results/results.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
student="$work/submissions/submission"
mkdir -p "$student"
zips=$(find "$upload" -maxdepth 1 -type f -name '*.zip' | wc -l)
if [[ -n "$(find "$upload" -maxdepth 2 -type d -name exercises -print -quit)" ]]; then
  cp -r "$upload/." "$student/"                      # a copy of the kit, or of exercises/
elif [[ "$zips" == 1 && -z "$(find "$upload" -maxdepth 1 -type f ! -name '*.zip' -print -quit)" ]]; then
  rmdir "$student"
  cp "$(find "$upload" -maxdepth 1 -type f -name '*.zip')" "$student.zip"   # a zip left packed: batch unpacks it
else
  # The files themselves: each source into its exercise's folder, headers beside each.
  for source in %SOURCES%; do
    mkdir -p "$student/exercises/$(dirname "$source")"
    found=$(find "$upload" -type f -name "$(basename "$source")" -print -quit)
    [[ -n "$found" ]] && cp "$found" "$student/exercises/$source"
    find "$upload" -type f -name '*.h' -exec cp {} "$student/exercises/$(dirname "$source")/" \;
  done
fi
mkdir -p "$(dirname "$results")"
if "$root/build/shadelab" batch "$work/submissions" --out "$work/out" --root "$root" --jobs "$(nproc)" \
     >"$work/batch.log" 2>&1 && [[ -s "$work/out/students/submission/report/gradescope.json" ]]; then
  cp "$work/out/students/submission/report/gradescope.json" "$results"
else
  cat "$work/batch.log" >&2
  printf '%s\n' '{"score": 0, "output": "The autograder could not grade this upload. Upload your three source files (color.cpp, lighting.cpp, texture.cpp) or a zip of your exercises/ folder.", "visibility": "visible", "tests": []}' >"$results"
fi
)SH";

void addEntry(struct archive* zip, const std::string& name, const std::string& bytes, int mode) {
  archive_entry* entry = archive_entry_new();
  archive_entry_set_pathname(entry, name.c_str());
  archive_entry_set_size(entry, static_cast<la_int64_t>(bytes.size()));
  archive_entry_set_filetype(entry, AE_IFREG);
  archive_entry_set_perm(entry, mode);
  archive_entry_set_mtime(entry, std::time(nullptr), 0);
  const bool ok = archive_write_header(zip, entry) == ARCHIVE_OK &&
                  archive_write_data(zip, bytes.data(), bytes.size()) == static_cast<la_ssize_t>(bytes.size());
  archive_entry_free(entry);
  if (!ok) throw std::runtime_error(name + ": cannot add it to the zip: " + archive_error_string(zip));
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

std::string runAutograderScript(const std::vector<std::string>& sources) {
  std::string list;
  for (const auto& s : sources) list += (list.empty() ? "" : " ") + s;
  std::string script = kRunAutograder;
  script.replace(script.find("%SOURCES%"), 9, list);
  return script;
}

int exportGradescope(const fs::path& root, const fs::path& zip_file, std::ostream& log) {
  const std::vector<std::string> sources = detail::defaultBuildConfig(root, {}).sources;
  if (!fs::is_directory(root / "solutions")) {
    log << "error: " << root.string() << " has no solutions/: the autograder renders its references from them\n";
    return 2;
  }
  const fs::path partial = zip_file.string() + ".partial";
  struct archive* zip = archive_write_new();
  archive_write_set_format_zip(zip);
  if (archive_write_open_filename(zip, partial.c_str()) != ARCHIVE_OK) {
    log << "error: " << zip_file.string() << ": " << archive_error_string(zip) << "\n";
    archive_write_free(zip);
    return 2;
  }
  std::size_t files = 0;
  try {
    addEntry(zip, "setup.sh", kSetup, 0755);
    addEntry(zip, "run_autograder", runAutograderScript(sources), 0755);
    for (const fs::path& file : repositoryFiles(root)) {
      if (!fs::is_regular_file(root / file)) continue;
      const auto perms = fs::status(root / file).permissions();
      const bool executable = (perms & fs::perms::owner_exec) != fs::perms::none;
      addEntry(zip, ("shadelab" / file).string(), readAll(root / file), executable ? 0755 : 0644);
      ++files;
    }
  } catch (const std::exception& e) {
    archive_write_free(zip);
    fs::remove(partial);
    log << "error: " << e.what() << "\n";
    return 2;
  }
  const bool closed = archive_write_close(zip) == ARCHIVE_OK;
  archive_write_free(zip);
  if (!closed) {
    fs::remove(partial);
    log << "error: " << zip_file.string() << ": cannot finish the zip\n";
    return 2;
  }
  fs::rename(partial, zip_file);
  log << "gradescope: " << zip_file.string() << " (setup.sh, run_autograder and " << files
      << " files of the repository in shadelab/); upload it as the assignment's autograder\n";
  return 0;
}

}  // namespace shadelab::grader

// One student's submission: where it is, whose it is, what it holds (internal
// to the batch grader).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader::detail {

struct Submission {
  std::string id;               // the file or folder name without extension: the student
  std::filesystem::path source; // the folder or archive as given
};

// Every submission in the folder, sorted by id. Throws std::runtime_error for a
// name used twice (e.g. alice/ and alice.zip).
std::vector<Submission> discoverSubmissions(const std::filesystem::path& folder);

// Unpacks an archive (or copies a folder) into `into` (created fresh) and
// returns the folder holding the exercise folders (NN_name/): the submission's
// exercises/, or its top level. Throws std::runtime_error saying what is wrong.
std::filesystem::path unpackSubmission(const Submission& submission, const std::filesystem::path& into);

// FNV-1a 64 over the relative paths and contents of the files the module is
// built from, as 16 hex digits: the same content gives the same hash.
std::string contentHash(const std::filesystem::path& exercises, const std::vector<std::string>& sources);

// Stable across machines and runs: which shard (0-based) a student belongs to.
int shardOf(const std::string& id, int shards);

}  // namespace shadelab::grader::detail

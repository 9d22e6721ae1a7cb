// One student's submission: where it is, whose it is, what it holds (internal
// to the batch grader).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::grader::detail {

struct Submission {
  std::string id;               // the file or folder name without extension: the student
  std::filesystem::path source; // the folder or archive as given
  std::string refused;          // why it is not graded ("refused: ...", "not graded: ..."); "" to grade it
};

// Why an id (a folder or archive name) cannot be a student's, or "": empty,
// starting with '.' or '-', holding a control character (\n, \r, \t, < 0x20,
// DEL, C1, bidirectional overrides) or bytes that are not UTF-8.
std::string refusedIdReason(std::string_view id);

// Every entry of the folder, sorted by id: the submissions (folders, .zip,
// .tar, .tar.gz, .tgz) and, with `refused` set, the entries that are not
// graded (a refused name, a file of another kind), so that the gradebook can
// list them. Throws std::runtime_error for an id used twice (alice/ and alice.zip).
std::vector<Submission> discoverSubmissions(const std::filesystem::path& folder);

// Unpacks an archive (or copies a folder) into `into` (created fresh) within
// the bounds of unpack.h, and returns the folder holding the exercise folders
// (NN_name/): the submission's exercises/, or its top level. Throws
// std::runtime_error naming the archive and entry and saying what to change.
std::filesystem::path unpackSubmission(const Submission& submission, const std::filesystem::path& into);

// FNV-1a 64 over the relative paths and contents of the files the module is
// built from, as 16 hex digits: the same content gives the same hash.
std::string contentHash(const std::filesystem::path& exercises, const std::vector<std::string>& sources);

// Stable across machines and runs: which shard (0-based) a student belongs to.
int shardOf(const std::string& id, int shards);

// FNV-1a (64 bits, 16 hex digits) of a text: the records' checksum.
std::string textHash(const std::string& text);

}  // namespace shadelab::grader::detail

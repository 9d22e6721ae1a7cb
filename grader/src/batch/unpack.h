// Unpacking a submission (internal to the batch grader): an archive read
// entry by entry through libarchive, or a folder copied, with every entry
// checked before a byte of it is written. Nothing is trusted: not the names
// (absolute, '..', control characters), not the types (links, devices, FIFOs,
// sockets), not the sizes the headers declare (bytes are counted as they are
// unpacked, so a 10 MB zip that inflates to 10 GB stops at the bound).
#pragma once

#include <cstdint>
#include <filesystem>

namespace shadelab::grader::detail {

struct UnpackLimits {
  // A submission is a few sources (the exercises' whole folder, scenes and
  // references included, is about 5 MB in 475 files), so these stop only
  // archives that are wrong or hostile.
  std::uint64_t max_entries = 10000;
  std::uint64_t max_entry_bytes = 16ull << 20;
  std::uint64_t max_total_bytes = 64ull << 20;
};

// Unpacks a .zip, .tar, .tar.gz or .tgz into `into` (created; it must not
// exist or be empty). Only regular files (mode 0644, or 0755 when executable)
// and directories are made, each with O_CREAT|O_EXCL|O_NOFOLLOW below `into`.
// On any refusal or read error, what was unpacked is removed and a
// std::runtime_error says which archive, which entry and how to fix it.
void unpackArchive(const std::filesystem::path& archive, const std::filesystem::path& into,
                   const UnpackLimits& limits = {});

// Copies a submission folder's regular files and directories into `into`
// (created) under the same limits; symbolic links are skipped (a link could
// point at anything on the grader's machine), devices, FIFOs and sockets
// refused.
void copySubmissionFolder(const std::filesystem::path& folder, const std::filesystem::path& into,
                          const UnpackLimits& limits = {});

}  // namespace shadelab::grader::detail

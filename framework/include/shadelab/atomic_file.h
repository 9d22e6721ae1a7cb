// Framework internals: students need not read this.
#pragma once

#include <filesystem>
#include <string_view>

namespace shadelab {

// Writes `content` to a temporary file beside `file` and renames it into place:
// readers see the old file or the whole new one, never half of it.
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

// Copies `from` to `to` the same way: `to` is the old file or the whole copy.
void copyFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to);

// A temporary path beside `file` that keeps its extension (for writers that
// choose the format by extension).
std::filesystem::path temporarySibling(const std::filesystem::path& file);

}  // namespace shadelab

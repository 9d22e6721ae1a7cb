// Framework internals: students need not read this.
// Reading an input file whole, with a size bound, and only when it is a
// regular file: a scene or mesh path that names /dev/zero, a FIFO or a
// 10 GB file must give an error, not hang or exhaust memory.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace shadelab::detail {

// what() is the reason without the file name (the caller adds it, with a line
// and column where it has one).
class BoundedReadError : public std::runtime_error {
 public:
  enum class Reason { Missing, NotRegular, TooLarge, Unreadable };
  BoundedReadError(Reason why, const std::string& message) : std::runtime_error(message), reason(why) {}
  Reason reason;
};

// The file's bytes. Opens without blocking (a FIFO), refuses anything but a
// regular file (symlinks are followed: the caller checks where they lead when
// that matters), and reads at most limit + 1 bytes, so the size is checked on
// what is read, not only on what stat said.
std::string readBoundedFile(const std::filesystem::path& file, std::uintmax_t limit);

// "4 MiB", "512 KiB", "100 bytes": a limit in words for messages.
std::string byteSize(std::uintmax_t bytes);

}  // namespace shadelab::detail

// Framework internals: students need not read this.
#include "bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace shadelab::detail {

std::string byteSize(std::uintmax_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string readBoundedFile(const std::filesystem::path& file, std::uintmax_t limit) {
  using Reason = BoundedReadError::Reason;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw BoundedReadError(Reason::Missing, "no such file");
    throw BoundedReadError(Reason::Unreadable,
                           std::string("cannot read the file (check its permissions): ") + std::strerror(e));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
    throw BoundedReadError(Reason::NotRegular,
                           "not a regular file (a device, a FIFO, a socket or a folder); give a plain file");
  const auto tooLarge = [&] {
    return BoundedReadError(Reason::TooLarge, "the file is larger than " + byteSize(limit) +
                                                  ", the most this input may be; is it the right file?");
  };
  if (std::uintmax_t(info.st_size) > limit) throw tooLarge();
  std::string text;
  text.resize(std::size_t(info.st_size) + 1);  // one byte more: a file that grew shows as too large
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > limit) throw tooLarge();
      text.resize(std::min<std::uintmax_t>(limit + 1, used * 2 + 4096));
    }
    const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw BoundedReadError(Reason::Unreadable, std::string("cannot read the file: ") + std::strerror(errno));
    if (n == 0) break;
    used += std::size_t(n);
  }
  if (used > limit) throw tooLarge();
  text.resize(used);
  return text;
}

}  // namespace shadelab::detail

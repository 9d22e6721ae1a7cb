#include "batch/unpack.h"

#include "batch/printable.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::grader::detail {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPlainFiles = "submit plain files and folders only, e.g. `zip -r alice.zip exercises`";

std::string shownName(std::string_view name) { return "\"" + printable(name) + "\""; }

std::string bytes(std::uint64_t n) {
  return n % (1u << 20) == 0 ? std::to_string(n >> 20) + " MiB" : std::to_string(n) + " bytes";
}

// A refusal of one entry; Unpacker::run turns it into the message.
struct Refusal {
  std::string entry, why;
};

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Fd& operator=(Fd&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  Fd(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// Creates entries below one folder, by name, with every check, and counts
// what is written against the limits.
class Unpacker {
 public:
  Unpacker(const fs::path& into, const UnpackLimits& limits) : limits_(limits) {
    fs::create_directories(into);
    if (!fs::is_empty(into)) throw std::runtime_error(into.string() + ": the folder to unpack into is not empty");
    root_ = Fd(::open(into.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (root_.get() < 0) throw std::runtime_error(into.string() + ": cannot open: " + std::strerror(errno));
  }

  // Counts one more entry and checks its size as declared, before any byte.
  void begin(const std::string& name, std::uint64_t declared_size) {
    if (++entries_ > limits_.max_entries)
      throw Refusal{"", "the archive holds more than " + std::to_string(limits_.max_entries) +
                            " entries; submit only your exercises/ folder"};
    written_ = 0;
    checkSize(name, declared_size, total_ + declared_size);
  }

  void directory(const std::string& name) {
    // "./", the first entry of `tar czf alice.tgz .`, is the folder itself.
    if (!name.empty() && name.find_first_not_of("./") == std::string::npos && name.find("..") == std::string::npos)
      return;
    const auto parts = components(name);
    openParents(name, parts, parts.size());
  }

  // An open, new, empty file for the entry; finish() sets its mode.
  Fd createFile(const std::string& name) {
    const auto parts = components(name);
    if (parts.empty()) throw Refusal{name, "has no file name"};
    const Fd parent = openParents(name, parts, parts.size() - 1);
    Fd fd(::openat(parent.get(), parts.back().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
    if (fd.get() < 0) {
      if (errno == EEXIST) throw Refusal{name, "appears twice in the archive (or also as a folder); keep one"};
      throw Refusal{name, std::string("cannot be created: ") + std::strerror(errno)};
    }
    return fd;
  }

  // Bytes of the current entry, counted as they come (not as declared), then written.
  void write(const std::string& name, int fd, const char* data, std::size_t size) {
    written_ += size;
    total_ += size;
    checkSize(name, written_, total_);
    for (std::size_t at = 0; at < size;) {
      const ssize_t n = ::write(fd, data + at, size - at);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw Refusal{name, std::string("cannot be written: ") + std::strerror(errno)};
      at += std::size_t(n);
    }
  }

  // Plain permissions only: never setuid, setgid or sticky, never writable by others.
  static void finish(const std::string& name, int fd, bool executable) {
    if (::fchmod(fd, executable ? 0755 : 0644) != 0)
      throw Refusal{name, std::string("cannot be created: ") + std::strerror(errno)};
  }

 private:
  // `entry` bytes for this entry and `total` for the archive so far (written,
  // or about to be when a header declares them).
  void checkSize(const std::string& name, std::uint64_t entry, std::uint64_t total) const {
    if (entry > limits_.max_entry_bytes)
      throw Refusal{name, "unpacks to more than " + bytes(limits_.max_entry_bytes) +
                              "; a source file is far smaller: leave build outputs and data out"};
    if (total > limits_.max_total_bytes)
      throw Refusal{"", "the archive unpacks to more than " + bytes(limits_.max_total_bytes) + " (at the entry " +
                            shownName(name) + "); submit only your exercises/ folder's sources"};
  }

  // "a/./b/" -> {"a", "b"}; refuses what could leave the folder or hide in a listing.
  static std::vector<std::string> components(const std::string& name) {
    if (name.empty()) throw Refusal{name, "has an empty name; " + std::string(kPlainFiles)};
    if (name.size() > 4096) throw Refusal{name.substr(0, 64) + "...", "has a name longer than 4096 bytes"};
    if (name[0] == '/')
      throw Refusal{name, "has an absolute path and would unpack outside its folder; make the archive from "
                          "inside your folder, with relative paths"};
    for (const char c : name)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        throw Refusal{name, "has a control character in its name; rename the file"};
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= name.size()) {
      const std::size_t slash = std::min(name.find('/', start), name.size());
      const std::string part = name.substr(start, slash - start);
      if (part == "..")
        throw Refusal{name, "has a '..' in its path and would unpack outside its folder; make the archive "
                            "from inside your folder, with relative paths"};
      if (!part.empty() && part != ".") parts.push_back(part);
      start = slash + 1;
    }
    if (parts.empty()) throw Refusal{name, "names no file or folder"};
    return parts;
  }

  // Opens (making them when missing) the first `count` components as folders,
  // never following a link; returns the last one.
  Fd openParents(const std::string& name, const std::vector<std::string>& parts, std::size_t count) const {
    Fd current(::dup(root_.get()));
    for (std::size_t k = 0; k < count; ++k) {
      if (::mkdirat(current.get(), parts[k].c_str(), 0755) != 0 && errno != EEXIST)
        throw Refusal{name, std::string("cannot be created: ") + std::strerror(errno)};
      Fd next(::openat(current.get(), parts[k].c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (next.get() < 0)
        throw Refusal{name, "passes through " + shownName(parts[k]) + ", which is a file, not a folder"};
      current = std::move(next);
    }
    return current;
  }

  UnpackLimits limits_;
  Fd root_;
  std::uint64_t entries_ = 0, written_ = 0, total_ = 0;
};

// Runs `body`; on a refusal or any other error removes what was unpacked and
// throws the message: "<source>: the entry "x" <why>" or "<source>: <why>".
template <typename Body>
void unpackOrClean(const fs::path& source, const fs::path& into, Body body) {
  std::string message;
  try {
    body();
    return;
  } catch (const Refusal& refusal) {
    message = refusal.entry.empty() ? refusal.why : "the entry " + shownName(refusal.entry) + " " + refusal.why;
  } catch (const std::exception& e) {
    message = e.what();
  }
  std::error_code ignored;
  for (const auto& e : fs::directory_iterator(into, ignored)) fs::remove_all(e.path(), ignored);
  throw std::runtime_error(source.string() + ": " + message);
}

const char* typeName(mode_t type) {
  switch (type) {
    case AE_IFLNK: return "is a symbolic link";
    case AE_IFCHR: return "is a character device";
    case AE_IFBLK: return "is a block device";
    case AE_IFIFO: return "is a FIFO (named pipe)";
    case AE_IFSOCK: return "is a socket";
    default: return "is of a type that is neither file nor folder";
  }
}

}  // namespace

void unpackArchive(const fs::path& archive_file, const fs::path& into, const UnpackLimits& limits) {
  Unpacker unpacker(into, limits);
  unpackOrClean(archive_file, into, [&] {
    // The archive itself: a regular file (a FIFO would block, /dev/zero has no
    // end) no larger than what may be unpacked plus the headers' overhead.
    const Fd fd(::open(archive_file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    struct stat info {};
    if (fd.get() < 0) throw Refusal{"", std::string("cannot open the archive: ") + std::strerror(errno)};
    if (::fstat(fd.get(), &info) != 0 || !S_ISREG(info.st_mode))
      throw Refusal{"", "the archive is not a regular file; submit a .zip, .tar, .tar.gz or .tgz file"};
    const std::uint64_t max_archive = limits.max_total_bytes + (16ull << 20);
    if (std::uint64_t(info.st_size) > max_archive)
      throw Refusal{"", "the archive is larger than " + bytes(max_archive) + "; submit only your exercises/ folder"};

    struct archive* a = archive_read_new();
    struct Closer {
      struct archive* a;
      ~Closer() { archive_read_free(a); }
    } closer{a};
    archive_read_support_filter_gzip(a);
    archive_read_support_format_tar(a);
    archive_read_support_format_zip(a);
    const auto error = [&] {
      const char* text = archive_error_string(a);
      return std::string(text ? text : "unknown error");
    };
    if (archive_read_open_fd(a, fd.get(), 65536) != ARCHIVE_OK)
      throw Refusal{"", "the archive cannot be read as a .zip, .tar or .tar.gz (" + error() + ")"};
    std::array<char, 65536> buffer;
    for (;;) {
      struct archive_entry* entry = nullptr;
      const int status = archive_read_next_header(a, &entry);
      if (status == ARCHIVE_EOF) break;
      if (status < ARCHIVE_WARN) throw Refusal{"", "the archive cannot be read: " + error() + "; make it again"};
      const char* raw_name = archive_entry_pathname(entry);
      const std::string name = raw_name ? raw_name : "";
      unpacker.begin(name, archive_entry_size_is_set(entry) ? std::uint64_t(archive_entry_size(entry)) : 0);
      if (const char* target = archive_entry_hardlink(entry))
        throw Refusal{name, "is a hard link (to " + shownName(target) + "); " + kPlainFiles};
      const mode_t type = archive_entry_filetype(entry);
      if (type == AE_IFDIR) {
        unpacker.directory(name);
        continue;
      }
      if (type != AE_IFREG) {
        const char* target = archive_entry_symlink(entry);
        throw Refusal{name, std::string(typeName(type)) + (target ? " (to " + shownName(target) + ")" : "") + "; " +
                                kPlainFiles};
      }
      const Fd out = unpacker.createFile(name);
      for (;;) {
        const la_ssize_t n = archive_read_data(a, buffer.data(), buffer.size());
        if (n == 0) break;
        if (n < 0) throw Refusal{name, "cannot be unpacked: " + error() + "; make the archive again"};
        unpacker.write(name, out.get(), buffer.data(), std::size_t(n));
      }
      Unpacker::finish(name, out.get(), (archive_entry_perm(entry) & 0111) != 0);
    }
  });
}

void copySubmissionFolder(const fs::path& folder, const fs::path& into, const UnpackLimits& limits) {
  Unpacker unpacker(into, limits);
  unpackOrClean(folder, into, [&] {
    std::array<char, 65536> buffer;
    // Not following links: a linked folder is skipped like a linked file.
    for (const auto& e : fs::recursive_directory_iterator(folder)) {
      const std::string name = e.path().lexically_relative(folder).generic_string();
      const fs::file_status status = e.symlink_status();
      if (fs::is_symlink(status)) continue;
      unpacker.begin(name, fs::is_regular_file(status) ? e.file_size() : 0);
      if (fs::is_directory(status)) {
        unpacker.directory(name);
        continue;
      }
      if (!fs::is_regular_file(status))
        throw Refusal{name, "is a device, a FIFO or a socket; " + std::string(kPlainFiles)};
      const Fd in(::open(e.path().c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
      struct stat info {};
      if (in.get() < 0 || ::fstat(in.get(), &info) != 0 || !S_ISREG(info.st_mode))
        throw Refusal{name, "cannot be read as a plain file"};
      const Fd out = unpacker.createFile(name);
      for (;;) {
        const ssize_t n = ::read(in.get(), buffer.data(), buffer.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Refusal{name, std::string("cannot be read: ") + std::strerror(errno)};
        if (n == 0) break;
        unpacker.write(name, out.get(), buffer.data(), std::size_t(n));
      }
      Unpacker::finish(name, out.get(), (info.st_mode & 0111) != 0);
    }
  });
}

}  // namespace shadelab::grader::detail

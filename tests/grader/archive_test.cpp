// Unpacking submissions (grader/src/batch/unpack.cpp): hostile archives made here
// with libarchive's writer (or patched by hand where the writer is honest)
// are refused with the archive and entry named, leave nothing behind, and
// write nothing outside the folder; a good archive unpacks exactly.
#include "batch/unpack.h"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
using shadelab::grader::detail::copySubmissionFolder;
using shadelab::grader::detail::unpackArchive;
using shadelab::grader::detail::UnpackLimits;

enum class Format { Zip, Tar, TarGz };

struct Entry {
  Entry(std::string name_, mode_t type_ = AE_IFREG, std::string data_ = "", std::uint64_t zeros_ = 0,
        int perm_ = 0644, std::string link_ = "", bool hardlink_ = false)
      : name(std::move(name_)), type(type_), data(std::move(data_)), zeros(zeros_), perm(perm_),
        link(std::move(link_)), hardlink(hardlink_) {}
  std::string name;
  mode_t type;
  std::string data;
  std::uint64_t zeros;  // then this many zero bytes (a bomb)
  int perm;
  std::string link;     // a symbolic link's target, or a hard link's
  bool hardlink;
};

void writeArchive(const fs::path& file, Format format, const std::vector<Entry>& entries) {
  archive* a = archive_write_new();
  if (format == Format::Zip) {
    archive_write_set_format_zip(a);
  } else {
    archive_write_set_format_pax_restricted(a);
    if (format == Format::TarGz) archive_write_add_filter_gzip(a);
  }
  ASSERT_EQ(archive_write_open_filename(a, file.c_str()), ARCHIVE_OK) << archive_error_string(a);
  const std::string zeros(1 << 20, '\0');
  for (const Entry& e : entries) {
    archive_entry* entry = archive_entry_new();
    archive_entry_set_pathname(entry, e.name.c_str());
    archive_entry_set_filetype(entry, e.type);
    archive_entry_set_perm(entry, mode_t(e.perm));
    if (e.hardlink) archive_entry_set_hardlink(entry, e.link.c_str());
    if (e.type == AE_IFLNK) archive_entry_set_symlink(entry, e.link.c_str());
    if (e.type == AE_IFCHR) archive_entry_set_rdev(entry, makedev(1, 3));  // /dev/null's numbers
    const bool has_data = e.type == AE_IFREG && !e.hardlink;
    archive_entry_set_size(entry, has_data ? la_int64_t(e.data.size() + e.zeros) : 0);
    ASSERT_EQ(archive_write_header(a, entry), ARCHIVE_OK) << e.name << ": " << archive_error_string(a);
    if (has_data) {
      archive_write_data(a, e.data.data(), e.data.size());
      for (std::uint64_t left = e.zeros; left > 0;) {
        const std::size_t n = std::size_t(std::min<std::uint64_t>(left, zeros.size()));
        archive_write_data(a, zeros.data(), n);
        left -= n;
      }
    }
    archive_entry_free(entry);
  }
  ASSERT_EQ(archive_write_close(a), ARCHIVE_OK) << archive_error_string(a);
  archive_write_free(a);
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class Unpack : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() / ("shadelab-archive-test-" + std::to_string(getpid()) + "-" +
                                        std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "submissions");
    into_ = dir_ / "work" / "src";
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // Every path under `root` (relative, folders with a trailing '/') with its mode.
  static std::map<std::string, int> tree(const fs::path& root) {
    std::map<std::string, int> out;
    std::error_code error;
    for (const auto& e : fs::recursive_directory_iterator(root, error)) {
      struct stat info {};
      lstat(e.path().c_str(), &info);
      const std::string name = e.path().lexically_relative(root).generic_string();
      out[S_ISDIR(info.st_mode) ? name + "/" : name] = int(info.st_mode & 07777);
    }
    return out;
  }

  // Unpacking must fail with a message that starts with the archive and
  // holds each of `mentions`; nothing may be left in the folder, and nothing
  // may appear beside it.
  void expectRefused(const fs::path& archive, std::initializer_list<std::string> mentions,
                     const UnpackLimits& limits = {}) {
    const auto before = tree(dir_);
    try {
      unpackArchive(archive, into_, limits);
      ADD_FAILURE() << archive << " was unpacked";
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(archive.string() + ": ", 0), 0u) << message;
      for (const auto& m : mentions) EXPECT_NE(message.find(m), std::string::npos) << m << " not in: " << message;
    }
    EXPECT_TRUE(!fs::exists(into_) || fs::is_empty(into_)) << "left behind in " << into_;
    auto after = tree(dir_);
    for (const auto& [name, mode] : after) {
      if (name.rfind("work/", 0) != 0) {
        EXPECT_TRUE(before.contains(name)) << name << " appeared outside the folder unpacked into";
      }
    }
  }

  fs::path archive(const std::string& name, Format format, const std::vector<Entry>& entries) {
    const fs::path file = dir_ / "submissions" / name;
    writeArchive(file, format, entries);
    return file;
  }

  fs::path dir_, into_;
};

TEST_F(Unpack, GoodArchivesUnpackExactlyWithPlainModes) {
  const std::vector<Entry> entries = {
      {"./", AE_IFDIR, "", 0, 0755},  // what `tar czf alice.tgz .` starts with
      {"exercises/", AE_IFDIR, "", 0, 0755},
      {"exercises/01_color/color.cpp", AE_IFREG, "int f() { return 1; }\n"},
      {"./exercises/02_lighting/lighting.cpp", AE_IFREG, std::string("a\0b", 3)},
      {"exercises/run.sh", AE_IFREG, "#!/bin/sh\n", 0, 04775},  // setuid, group-writable: dropped
      {"exercises/notes.txt", AE_IFREG, "x", 0, 0666},
      {"deep/a/b/c.txt", AE_IFREG, ""},  // folders without entries of their own
      {"a ../x", AE_IFREG, "inside"},   // a folder named "a ..": no way out
  };
  const std::map<std::string, int> expected = {
      {"exercises/", 0755},           {"exercises/01_color/", 0755},       {"exercises/01_color/color.cpp", 0644},
      {"exercises/02_lighting/", 0755}, {"exercises/02_lighting/lighting.cpp", 0644}, {"exercises/run.sh", 0755},
      {"exercises/notes.txt", 0644},  {"deep/", 0755},  {"deep/a/", 0755}, {"deep/a/b/", 0755},
      {"deep/a/b/c.txt", 0644},       {"a ../", 0755},  {"a ../x", 0644}};
  const mode_t old_umask = umask(022);
  for (const auto& [name, format] : {std::pair{"good.zip", Format::Zip}, std::pair{"good.tar", Format::Tar},
                                     std::pair{"good.tar.gz", Format::TarGz}}) {
    fs::remove_all(into_);
    unpackArchive(archive(name, format, entries), into_);
    EXPECT_EQ(tree(into_), expected) << name;
    EXPECT_EQ(readText(into_ / "exercises/01_color/color.cpp"), "int f() { return 1; }\n") << name;
    EXPECT_EQ(readText(into_ / "exercises/02_lighting/lighting.cpp"), std::string("a\0b", 3)) << name;
    EXPECT_EQ(readText(into_ / "a ../x"), "inside") << name;
  }
  umask(old_umask);
}

TEST_F(Unpack, PathsOutsideTheFolderAreRefused) {
  expectRefused(archive("dotdot.tar", Format::Tar, {{"ok.txt", AE_IFREG, "fine"}, {"../evil.txt", AE_IFREG, "x"}}),
                {"the entry \"../evil.txt\"", "'..'", "relative paths"});
  expectRefused(archive("middle.zip", Format::Zip, {{"exercises/../../evil.txt", AE_IFREG, "x"}}), {"'..'"});
  // The old listing parser took the text after the last space as the name.
  expectRefused(archive("space.tar.gz", Format::TarGz, {{"../evil y", AE_IFREG, "x"}}), {"\"../evil y\"", "'..'"});
  expectRefused(archive("absolute.tar", Format::Tar, {{"/tmp/evil.txt", AE_IFREG, "x"}}),
                {"\"/tmp/evil.txt\"", "absolute path"});
  expectRefused(archive("newline.tar", Format::Tar, {{"exercises/a\nb.cpp", AE_IFREG, "x"}}),
                {"\"exercises/a\\nb.cpp\"", "control character"});
}

TEST_F(Unpack, LinksDevicesFifosAndSocketsAreRefused) {
  expectRefused(archive("symlink.tar", Format::Tar, {{"exercises/color.cpp", AE_IFLNK, "", 0, 0777, "/etc/passwd"}}),
                {"\"exercises/color.cpp\" is a symbolic link (to \"/etc/passwd\")", "submit plain files"});
  expectRefused(archive("symlink.zip", Format::Zip, {{"link", AE_IFLNK, "", 0, 0777, "../../.."}}),
                {"\"link\" is a symbolic link"});
  expectRefused(archive("hardlink.tar", Format::Tar,
                        {{"a.txt", AE_IFREG, "x"}, {"b.txt", AE_IFREG, "", 0, 0644, "a.txt", true}}),
                {"\"b.txt\" is a hard link (to \"a.txt\")"});
  expectRefused(archive("fifo.tar", Format::Tar, {{"pipe", AE_IFIFO}}), {"\"pipe\" is a FIFO"});
  expectRefused(archive("chardev.tar", Format::Tar, {{"null", AE_IFCHR}}), {"\"null\" is a character device"});
  expectRefused(archive("blockdev.tar", Format::Tar, {{"disk", AE_IFBLK}}), {"\"disk\" is a block device"});
  // (tar and zip cannot hold a socket; the folder test has one)
}

TEST_F(Unpack, BombsStopAtTheBounds) {
  // One entry of 100 MiB of zeros (about 100 KB zipped): refused from its header.
  expectRefused(archive("bomb.zip", Format::Zip, {{"zeros.bin", AE_IFREG, "", 100ull << 20}}),
                {"\"zeros.bin\" unpacks to more than 16 MiB"});
  // Five entries of 15 MiB: each fine, 75 MiB in all.
  std::vector<Entry> five;
  for (int i = 0; i < 5; ++i) five.push_back({"part" + std::to_string(i), AE_IFREG, "", 15ull << 20});
  expectRefused(archive("five.tgz", Format::TarGz, five),
                {"the archive unpacks to more than 64 MiB (at the entry \"part4\")"});
  // Too many entries (empty files).
  std::vector<Entry> many;
  for (int i = 0; i <= 10000; ++i) many.push_back({"f/" + std::to_string(i), AE_IFREG, ""});
  expectRefused(archive("many.tar", Format::Tar, many), {"more than 10000 entries"});
  // Smaller limits, as given.
  expectRefused(archive("small.tar", Format::Tar, {{"a", AE_IFREG, std::string(2000, 'a')}}), {"\"a\" unpacks to more than 1000 bytes"},
                {10, 1000, 1000});
}

TEST_F(Unpack, SizesAreCountedAsWrittenNotTakenFromTheHeaders) {
  // A zip whose headers (local, central directory) say 1000 bytes while its
  // deflate stream inflates to 100 MiB: it must stop at the 16 MiB bound.
  const fs::path file = archive("liar.zip", Format::Zip, {{"zeros.bin", AE_IFREG, "", 100ull << 20}});
  std::string bytes = readText(file);
  const std::uint32_t real = 100u << 20, claimed = 1000;
  int patched = 0;
  for (std::size_t at = 0; at + 4 <= bytes.size(); ++at)
    if (std::memcmp(&bytes[at], &real, 4) == 0) std::memcpy(&bytes[at], &claimed, 4), ++patched;
  ASSERT_GE(patched, 1);
  std::ofstream(file, std::ios::binary) << bytes;
  expectRefused(file, {"\"zeros.bin\" unpacks to more than 16 MiB"});
}

TEST_F(Unpack, DuplicatesConflictsAndBrokenArchivesAreRefused) {
  expectRefused(archive("twice.tar", Format::Tar, {{"a.txt", AE_IFREG, "1"}, {"a.txt", AE_IFREG, "2"}}),
                {"\"a.txt\" appears twice"});
  expectRefused(archive("conflict.tar", Format::Tar, {{"a", AE_IFREG, "1"}, {"a/b.txt", AE_IFREG, "2"}}),
                {"\"a/b.txt\" passes through \"a\", which is a file"});
  const fs::path garbage = dir_ / "submissions" / "garbage.zip";
  std::ofstream(garbage) << std::string(4096, 'x');
  expectRefused(garbage, {"cannot be read"});
  const fs::path fifo = dir_ / "submissions" / "fifo.zip";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectRefused(fifo, {"not a regular file"});  // and no hang
}

TEST_F(Unpack, FoldersAreCopiedWithinTheSameRules) {
  const fs::path folder = dir_ / "submissions" / "alice";
  fs::create_directories(folder / "exercises" / "01_color");
  std::ofstream(folder / "exercises" / "01_color" / "color.cpp") << "ok";
  fs::create_symlink("/etc/passwd", folder / "exercises" / "passwd");  // skipped
  copySubmissionFolder(folder, into_);
  EXPECT_EQ(tree(into_), (std::map<std::string, int>{{"exercises/", 0755},
                                                     {"exercises/01_color/", 0755},
                                                     {"exercises/01_color/color.cpp", 0644}}));
  // A FIFO, then (in its place) a socket.
  for (const bool socket_instead : {false, true}) {
    fs::remove_all(into_);
    const fs::path special = folder / "exercises" / "special";
    fs::remove(special);
    if (socket_instead) {
      const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
      sockaddr_un address{};
      address.sun_family = AF_UNIX;
      std::strncpy(address.sun_path, special.c_str(), sizeof address.sun_path - 1);
      ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0) << special;
      close(fd);
    } else {
      ASSERT_EQ(mkfifo(special.c_str(), 0600), 0);
    }
    try {
      copySubmissionFolder(folder, into_);
      ADD_FAILURE() << "a folder with a FIFO or socket was copied";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("\"exercises/special\" is a device, a FIFO or a socket"),
                std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(fs::is_empty(into_));
  }
}

}  // namespace

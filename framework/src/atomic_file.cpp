// Framework internals: students need not read this.
#include "shadelab/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>

namespace shadelab {

std::filesystem::path temporarySibling(const std::filesystem::path& file) {
  static std::atomic<unsigned> counter{0};
  return file.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                               file.filename().string());
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  const auto temporary = temporarySibling(file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary);
      throw std::runtime_error(file.string() + ": cannot write file");
    }
  }
  std::filesystem::rename(temporary, file);
}

void copyFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (!to.parent_path().empty()) std::filesystem::create_directories(to.parent_path());
  const auto temporary = temporarySibling(to);
  std::error_code error;
  if (!std::filesystem::copy_file(from, temporary, std::filesystem::copy_options::overwrite_existing, error)) {
    std::filesystem::remove(temporary);
    throw std::runtime_error(to.string() + ": cannot copy " + from.string() + ": " + error.message());
  }
  std::filesystem::rename(temporary, to);
}

}  // namespace shadelab

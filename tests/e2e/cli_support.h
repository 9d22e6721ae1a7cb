// Running the shadelab CLI from the end-to-end tests.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace e2e {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline CommandResult runShadelab(const std::string& arguments) {
  const std::string command = std::string(SHADELAB_BUILD_DIR) + "/shadelab " + arguments + " 2>&1";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("shadelab-e2e-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

inline fs::path moduleFile(const std::string& name) { return fs::path(SHADELAB_BUILD_DIR) / "modules" / (name + ".so"); }

inline bool haveSolutions() { return fs::exists(moduleFile("shadelab_solutions")); }

// Runs Chromium headless (scripts/packages.txt) on a local file; returns its stdout.
inline std::string chromium(const std::string& arguments) {
  const std::string command =
      "timeout 90 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars " +
      arguments + " 2>/dev/null";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

inline bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

}  // namespace e2e

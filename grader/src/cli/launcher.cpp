// build/shadelab: starts the CLI (shadelab-cli beside it) with glibc's
// huge-page malloc already on, so the CLI does not execute itself again to
// turn it on (each start-up of the CLI loads some 260 shared libraries, about
// 0.3 s: docs/performance.md), and starts the viewer (shadelab-view) for
// `shadelab view`, which then loads none of the CLI's libraries. Links nothing
// but the C++ runtime.
#include "shadelab/huge_pages.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "error: cannot find the shadelab executable's folder: %s\n", std::strerror(errno));
    return 2;
  }
  std::string dir(self, static_cast<std::size_t>(n));
  dir.erase(dir.rfind('/') + 1);
  const bool view = argc > 1 && std::strcmp(argv[1], "view") == 0;
  const std::string program = dir + (view ? "shadelab-view" : "shadelab-cli");
  shadelab::requestHugePageMalloc();
  if (view) {
    argv[1] = const_cast<char*>(program.c_str());
    execv(program.c_str(), argv + 1);
  } else {
    execv(program.c_str(), argv);
  }
  std::fprintf(stderr, "error: cannot start %s: %s (build the target %s)\n", program.c_str(), std::strerror(errno),
               view ? "shadelab-view" : "shadelab");
  return 2;
}

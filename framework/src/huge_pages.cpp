#include "shadelab/huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace shadelab {

bool requestHugePageMalloc() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return false;
  const std::string value = tunables != nullptr && *tunables != '\0'
                                ? std::string(tunables) + ":glibc.malloc.hugetlb=1"
                                : std::string("glibc.malloc.hugetlb=1");
  setenv("GLIBC_TUNABLES", value.c_str(), 1);
  return true;
}

void enableHugePageMalloc(char** argv) {
  if (requestHugePageMalloc()) execv("/proc/self/exe", argv);
}

}  // namespace shadelab

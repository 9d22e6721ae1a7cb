// EX3.7 nearestPowerOfTwo: the size gluBuild2DMipmaps rescales to, up to 2^30.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <utility>

#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

EX03_TEST(EX3_7_nearestPowerOfTwo, MeasuredValues) {
  const std::pair<int, int> measured[] = {{1, 1},    {2, 2},     {3, 4},      {5, 4},    {6, 8},
                                          {12, 16},  {96, 128},  {100, 128},  {640, 512}, {768, 1024},
                                          {4, 4},    {7, 8},     {47, 32},    {48, 64},  {16384, 16384}};
  for (const auto& [n, expected] : measured) {
    const int got = ex03.nearestPowerOfTwo(n);
    EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected
                             << " [the power of two below n, or the one above when n >= 1.5 times it; "
                                "gl-numerics §4]";
  }
}

EX03_TEST(EX3_7_nearestPowerOfTwo, EverySizeUpTo5000) {
  int failures = 0;
  for (int n = 1; n <= 5000 && failures < 10; ++n) {
    const int got = ex03.nearestPowerOfTwo(n), expected = powerModel(n);
    if (got != expected) ++failures;
    EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected;
  }
}

EX03_TEST(EX3_7_nearestPowerOfTwo, AroundEachPowerOfTwo) {
  for (int k = 1; k <= 29; ++k) {
    const int p = 1 << k;
    for (int n : {p - 1, p, p + 1, p + p / 2 - 1, p + p / 2, p + p / 2 + 1, 2 * p - 1}) {
      if (n < 1 || n >= (1 << 30)) continue;
      const int got = ex03.nearestPowerOfTwo(n), expected = powerModel(n);
      EXPECT_EQ(got, expected) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected " << expected
                               << " [around 2^" << k << ": 1.5 x 2^" << k << " = " << p + p / 2
                               << " is the first to round up]";
    }
  }
}

// Calls f(n) in a forked child, so that a call that never returns (an endless
// loop) fails the test instead of hanging the run. Returns true with `value`
// set, or false with `why`.
bool callInChild(int (*f)(int), int n, int seconds, int& value, std::string& why) {
  int fds[2];
  if (pipe(fds) != 0) {
    why = "pipe() failed";
    return false;
  }
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    why = "fork() failed";
    return false;
  }
  if (child == 0) {
    close(fds[0]);
    alarm(static_cast<unsigned>(seconds) + 5);  // in case the parent is gone
    char message[1 + sizeof(int)] = {0};
    try {
      const int result = f(n);
      message[0] = 1;
      std::memcpy(message + 1, &result, sizeof result);
    } catch (...) {
      message[0] = 2;
    }
    const ssize_t written = write(fds[1], message, sizeof message);
    _exit(written == static_cast<ssize_t>(sizeof message) ? 0 : 1);
  }
  close(fds[1]);
  pollfd p{fds[0], POLLIN, 0};
  int ready = 0;
  do {
    ready = poll(&p, 1, seconds * 1000);
  } while (ready < 0 && errno == EINTR);
  char message[1 + sizeof(int)] = {0};
  const ssize_t got = ready > 0 ? read(fds[0], message, sizeof message) : 0;
  close(fds[0]);
  if (ready <= 0) kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  if (ready <= 0) {
    why = "did not return within " + std::to_string(seconds) + " s (an endless loop?)";
    return false;
  }
  if (got != static_cast<ssize_t>(sizeof message) || message[0] != 1) {
    why = message[0] == 2 ? std::string("threw an exception")
          : WIFSIGNALED(status) ? "crashed with signal " + std::to_string(WTERMSIG(status))
                                : std::string("exited without a result");
    return false;
  }
  std::memcpy(&value, message + 1, sizeof value);
  return true;
}

// 2^30 is the largest power of two an int holds; the sizes that round to it
// must not overflow on the way (a loop on power * 2 <= n never ends at n >= 2^30:
// 2^31 overflows). Sizes >= 1.5 x 2^30 would need 2^31 and are outside the contract.
EX03_TEST(EX3_7_nearestPowerOfTwo, LargestSizesDoNotOverflow) {
  (void)ex03.nearestPowerOfTwo(1);  // a stub throws here, in this process
  for (int n : {(1 << 30) - 1, 1 << 30, (1 << 30) + 1, (1 << 30) + (1 << 29) - 1}) {
    int got = 0;
    std::string why;
    if (!callInChild(ex03.nearestPowerOfTwo, n, 3, got, why)) {
      ADD_FAILURE() << "nearestPowerOfTwo(" << n << ") " << why << ", expected " << (1 << 30)
                    << " [2^30 is an int; 2 x 2^30 is not]";
      continue;
    }
    EXPECT_EQ(got, 1 << 30) << "nearestPowerOfTwo(" << n << ") returned " << got << ", expected 2^30 = "
                            << (1 << 30);
  }
}

}  // namespace
}  // namespace shadelab::texture_test

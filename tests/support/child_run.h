// Runs a piece of a test in a forked child and reports what it threw and its
// peak memory: for inputs that must fail with a bounded amount of memory (a
// PNG declaring 60000 x 60000 pixels, a scene nested 100,000 deep, an archive
// bomb). The child has an address-space limit, so a missing bound shows as a
// std::bad_alloc in the message rather than as a machine swapping.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <string>

namespace shadelab::testing {

struct ChildRun {
  bool finished = false;  // the child exited normally (no crash, no signal)
  bool threw = false;     // the body threw
  std::string message;    // what() of what it threw
  long peak_rss_mib = 0;  // the child's peak resident set size
};

template <typename Body>
ChildRun runInChild(Body body, unsigned long address_space_limit = 4ul << 30) {
  ChildRun run;
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return run;
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fds[0]);
    const rlimit limit{address_space_limit, address_space_limit};
    setrlimit(RLIMIT_AS, &limit);
    std::string report = "-";
    try {
      body();
    } catch (const std::exception& e) {
      report = std::string("!") + e.what();
    } catch (...) {
      report = "!(not a std::exception)";
    }
    for (std::size_t at = 0; at < report.size();) {
      const ssize_t n = write(pipe_fds[1], report.data() + at, report.size() - at);
      if (n <= 0) break;
      at += std::size_t(n);
    }
    _exit(0);
  }
  close(pipe_fds[1]);
  std::string report;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) report.append(buffer, std::size_t(n));
  close(pipe_fds[0]);
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return run;
  run.finished = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !report.empty();
  run.threw = !report.empty() && report[0] == '!';
  run.message = run.threw ? report.substr(1) : "";
  run.peak_rss_mib = usage.ru_maxrss / 1024;  // kilobytes on Linux
  return run;
}

}  // namespace shadelab::testing

// shadelab-unit-server MODULE: loads a student's module and answers the
// unit-test proxy's calls (fd 3: a socket, fd 4: the shared call channel;
// shadelab/module/remote.h). The grader starts it only inside the sandbox
// (docs/isolation.md, "Unit tests"); it holds no verdict: the trusted test
// program checks every answer.
#include "shadelab/implementation.h"
#include "shadelab/module/remote.h"
#include "shadelab/module/wire.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <string>

namespace {

void sendLoadError(const std::string& text) {
  // The "ready" slot carries the reason instead: kind Exception + the text.
  shadelab::wire::Writer body;
  shadelab::wire::put(body, static_cast<std::uint8_t>(shadelab::remote::ReplyKind::Exception));
  shadelab::wire::put(body, text);
  const auto size = static_cast<std::uint32_t>(body.str().size());
  [[maybe_unused]] ssize_t w = write(3, &size, sizeof size);
  w = write(3, body.str().data(), body.str().size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: shadelab-unit-server MODULE (started by the grader, talks on fd 3)\n");
    return 2;
  }
  // What the student's code prints goes nowhere: fd 3 is the only channel.
  const int null = open("/dev/null", O_RDWR);
  dup2(null, 1);
  dup2(null, 2);
  try {
    const auto impl = shadelab::Implementation::load(argv[1]);
    return shadelab::remote::serveCalls(*impl, 3, 4);
  } catch (const std::exception& e) {
    sendLoadError(e.what());
    return 1;
  }
}

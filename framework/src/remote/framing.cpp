// Framework internals: students need not read this.
#include "framing.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace shadelab::remote::detail {

namespace {

bool sendAll(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t sent = send(fd, data, n, MSG_NOSIGNAL);  // a dead peer is an error, not SIGPIPE
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    n -= static_cast<std::size_t>(sent);
  }
  return true;
}

FrameStatus readAll(int fd, char* into, std::size_t n, std::optional<Clock::time_point> deadline) {
  while (n > 0) {
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return FrameStatus::TimedOut;
      pollfd p{fd, POLLIN, 0};
      const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
      if (ready < 0 && errno != EINTR) return FrameStatus::Closed;
      if (ready <= 0) continue;
    }
    const ssize_t got = read(fd, into, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return FrameStatus::Closed;
    into += got;
    n -= static_cast<std::size_t>(got);
  }
  return FrameStatus::Ok;
}

}  // namespace

bool sendFrame(int fd, const std::string& body) {
  if (body.size() > kMaxMessageBytes) return false;
  // One send for length and body: a call is one wake-up of the other side.
  std::string frame(sizeof(std::uint32_t), '\0');
  const auto size = static_cast<std::uint32_t>(body.size());
  std::memcpy(frame.data(), &size, sizeof size);
  frame += body;
  return sendAll(fd, frame.data(), frame.size());
}

FrameStatus readFrame(int fd, std::string& body, std::optional<Clock::time_point> deadline) {
  std::uint32_t size = 0;
  if (const FrameStatus s = readAll(fd, reinterpret_cast<char*>(&size), sizeof size, deadline); s != FrameStatus::Ok)
    return s;
  if (size > kMaxMessageBytes) return FrameStatus::TooLong;
  body.resize(size);
  return readAll(fd, body.data(), size, deadline);
}

}  // namespace shadelab::remote::detail

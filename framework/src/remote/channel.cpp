// Framework internals: students need not read this.
#include "channel.h"

#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace shadelab::remote::detail {

namespace {

enum State : std::uint32_t { kIdle = 0, kCall = 1, kReply = 2 };

struct Header {
  std::atomic<std::uint32_t> state;
  std::atomic<std::uint32_t> length;
};
constexpr std::size_t kDataOffset = 64;

Header& header(void* map) { return *static_cast<Header*>(map); }
char* data(void* map) { return static_cast<char*>(map) + kDataOffset; }

void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t seen, long nanoseconds) {
  const timespec timeout{0, nanoseconds};
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, seen, &timeout, nullptr, 0);
}
void futexWake(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE, 1, nullptr, nullptr, 0);
}

// Waits until the state is `want`: spins for up to `spin` (the answer to a
// quick call comes back within microseconds), then sleeps in 2 ms steps,
// asking `alive` every 20 ms. Closed when `alive` says no, TimedOut at the
// deadline. The spin adapts: it grows while answers arrive within it and
// shrinks when they do not (on a loaded machine the other side is often not
// running, and spinning would only take its CPU).
FrameStatus waitFor(std::atomic<std::uint32_t>& state, std::uint32_t want, std::chrono::microseconds& spin,
                    std::optional<Clock::time_point> deadline, const std::function<bool()>& alive) {
  constexpr auto kMaxSpin = std::chrono::microseconds(200);
  const auto start = Clock::now();
  for (unsigned i = 0;; ++i) {
    if (state.load(std::memory_order_acquire) == want) {
      spin = std::min(kMaxSpin, spin * 2 + std::chrono::microseconds(2));
      return FrameStatus::Ok;
    }
    __builtin_ia32_pause();
    if (i % 64 == 0 && Clock::now() - start > spin) break;
  }
  spin /= 4;
  auto next_check = Clock::now();
  for (;;) {
    const std::uint32_t seen = state.load(std::memory_order_acquire);
    if (seen == want) return FrameStatus::Ok;
    const auto now = Clock::now();
    if (deadline && now > *deadline) return FrameStatus::TimedOut;
    if (now >= next_check) {
      if (!alive()) return FrameStatus::Closed;
      next_check = now + std::chrono::milliseconds(20);
    }
    futexWait(state, seen, 2'000'000);
  }
}

}  // namespace

SharedChannel SharedChannel::create(std::size_t capacity) {
  const int fd = memfd_create("shadelab-calls", MFD_CLOEXEC);
  if (fd < 0) throw std::runtime_error(std::string("memfd_create: ") + std::strerror(errno));
  const std::size_t size = kDataOffset + capacity;
  if (ftruncate(fd, static_cast<off_t>(size)) != 0) {
    close(fd);
    throw std::runtime_error(std::string("ftruncate: ") + std::strerror(errno));
  }
  void* map = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (map == MAP_FAILED) {
    close(fd);
    throw std::runtime_error(std::string("mmap: ") + std::strerror(errno));
  }
  return SharedChannel(fd, map, capacity);
}

SharedChannel SharedChannel::attach(int fd) {
  struct stat st{};
  if (fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) <= kDataOffset)
    throw std::runtime_error("the call channel is missing");
  const auto size = static_cast<std::size_t>(st.st_size);
  void* map = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (map == MAP_FAILED) throw std::runtime_error(std::string("mmap: ") + std::strerror(errno));
  return SharedChannel(fd, map, size - kDataOffset);
}

SharedChannel::SharedChannel(SharedChannel&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), map_(std::exchange(other.map_, nullptr)),
      capacity_(std::exchange(other.capacity_, 0)), spin_(other.spin_) {}

SharedChannel& SharedChannel::operator=(SharedChannel&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = std::exchange(other.fd_, -1);
    map_ = std::exchange(other.map_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
    spin_ = other.spin_;
  }
  return *this;
}

SharedChannel::~SharedChannel() { reset(); }

void SharedChannel::reset() {
  if (map_ != nullptr) munmap(map_, kDataOffset + capacity_);
  if (fd_ >= 0) close(fd_);
  map_ = nullptr;
  fd_ = -1;
}

bool SharedChannel::put(std::uint32_t state, const std::string& body) {
  if (body.size() > capacity_) return false;
  std::memcpy(data(map_), body.data(), body.size());
  header(map_).length.store(static_cast<std::uint32_t>(body.size()), std::memory_order_relaxed);
  header(map_).state.store(state, std::memory_order_release);
  futexWake(header(map_).state);
  return true;
}

bool SharedChannel::sendCall(const std::string& body) { return put(kCall, body); }

bool SharedChannel::sendReply(const std::string& body) { return put(kReply, body); }

FrameStatus SharedChannel::awaitReply(std::string& body, Clock::time_point deadline,
                                      const std::function<bool()>& alive) {
  const FrameStatus s = waitFor(header(map_).state, kReply, spin_, deadline, alive);
  if (s != FrameStatus::Ok) return s;
  // Read once, check, copy: the other side may still be writing.
  const std::uint32_t length = header(map_).length.load(std::memory_order_relaxed);
  if (length > capacity_) return FrameStatus::TooLong;
  body.assign(data(map_), length);
  header(map_).state.store(kIdle, std::memory_order_release);
  return FrameStatus::Ok;
}

FrameStatus SharedChannel::awaitCall(std::string& body, const std::function<bool()>& alive) {
  const FrameStatus s = waitFor(header(map_).state, kCall, spin_, std::nullopt, alive);
  if (s != FrameStatus::Ok) return s;
  const std::uint32_t length = header(map_).length.load(std::memory_order_relaxed);
  if (length > capacity_) return FrameStatus::TooLong;
  body.assign(data(map_), length);
  return FrameStatus::Ok;
}


}  // namespace shadelab::remote::detail

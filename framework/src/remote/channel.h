// Framework internals: students need not read this.
// The call channel of shadelab/module/remote.h: one message at a time in a
// shared memory region, the waiting side spinning briefly (adaptively), then
// sleeping on a futex. A socket round trip costs 15-25 us on the 2-core VMs this runs on
// (two wake-ups), and some unit tests make 300,000 calls; here a call that is
// answered within the spin costs well under a microsecond of waiting.
//
// The server side is untrusted: it can write anything into the region at any
// time. The client copies a reply out (bounded by the capacity) before it
// reads a byte of it, and never trusts the state word beyond "look now".
#pragma once

#include "framing.h"

#include <cstddef>
#include <functional>
#include <string>

namespace shadelab::remote::detail {

class SharedChannel {
 public:
  // The client creates the region (a memfd of `capacity` bytes of messages,
  // touched pages only) and hands fd() to the server, which attaches to it.
  static SharedChannel create(std::size_t capacity);
  static SharedChannel attach(int fd);
  SharedChannel(SharedChannel&& other) noexcept;
  SharedChannel& operator=(SharedChannel&& other) noexcept;
  SharedChannel(const SharedChannel&) = delete;
  SharedChannel& operator=(const SharedChannel&) = delete;
  ~SharedChannel();

  int fd() const { return fd_; }
  std::size_t capacity() const { return capacity_; }

  // The client: send a call, then wait for its reply until `deadline`;
  // `alive` is asked now and then (false: the server is gone, Closed).
  bool sendCall(const std::string& body);
  FrameStatus awaitReply(std::string& body, Clock::time_point deadline, const std::function<bool()>& alive);

  // The server: wait for a call (Closed once `alive` says the client is
  // gone), then answer it.
  FrameStatus awaitCall(std::string& body, const std::function<bool()>& alive);
  bool sendReply(const std::string& body);

 private:
  SharedChannel(int fd, void* map, std::size_t capacity) : fd_(fd), map_(map), capacity_(capacity) {}
  void reset();
  bool put(std::uint32_t state, const std::string& body);  // a message, then the state that announces it
  int fd_ = -1;
  void* map_ = nullptr;
  std::size_t capacity_ = 0;
  std::chrono::microseconds spin_{50};  // how long a wait spins before it sleeps (adapts)
};

}  // namespace shadelab::remote::detail

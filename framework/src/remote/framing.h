// Framework internals: students need not read this.
// Length-prefixed messages over a socket (shadelab/module/remote.h), with a
// deadline on the reading side, and the per-function glue both ends share.
#pragma once

#include "shadelab/module/remote.h"
#include "shadelab/module/wire.h"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace shadelab::remote::detail {

using Clock = std::chrono::steady_clock;

enum class Track { Math, Gl };

// Sends one message (u32 length + body); false when the peer has gone.
bool sendFrame(int fd, const std::string& body);

enum class FrameStatus { Ok, Closed, TooLong, TimedOut };
// Reads one message; nullopt deadline = wait for ever (the server's side).
FrameStatus readFrame(int fd, std::string& body, std::optional<Clock::time_point> deadline);

template <typename A>
constexpr bool kIsOutParameter = std::is_lvalue_reference_v<A> && !std::is_const_v<std::remove_reference_t<A>>;

// A non-const reference argument (an out parameter) goes back after the result.
template <typename A, typename V>
void putBack(wire::Writer& out, const V& value) {
  if constexpr (kIsOutParameter<A>) wire::put(out, value);
}

// The function-index bit of a batch: many calls of one function in one
// message (u64 count, then each call's arguments; the reply: each result).
constexpr std::uint8_t kManyCalls = 0x80;

// The server: decode one call's arguments, call, encode the result and the
// out parameters.
template <typename R, typename... A>
void invokeOne(R (*f)(A...), wire::Reader& in, wire::Writer& out) {
  std::tuple<std::remove_cvref_t<A>...> args;
  std::apply([&](auto&... a) { (wire::get(in, a), ...); }, args);
  if constexpr (std::is_void_v<R>) {
    std::apply(f, args);
  } else {
    wire::put(out, std::apply(f, args));
  }
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (putBack<A>(out, std::get<I>(args)), ...);
  }(std::index_sequence_for<A...>{});
}

template <typename R, typename... A>
void invoke(R (*f)(A...), wire::Reader& in, wire::Writer& out, bool many) {
  std::uint64_t calls = 1;
  if (many) wire::get(in, calls);
  if (calls > in.left() + 1) throw wire::DecodeError("more calls than the message holds");
  for (std::uint64_t i = 0; i < calls; ++i) invokeOne(f, in, out);
  in.expectEnd();
}

}  // namespace shadelab::remote::detail

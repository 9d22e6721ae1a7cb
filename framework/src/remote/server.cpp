// Framework internals: students need not read this.
// The server half of shadelab/module/remote.h: runs inside the sandbox, with
// the student's module loaded, and answers one call at a time.
#include "channel.h"
#include "framing.h"

#include <poll.h>

#include "shadelab/implementation.h"

#include <array>
#include <functional>
#include <new>

namespace shadelab::remote {

namespace {

using detail::Track;
using Handler = std::function<void(wire::Reader&, wire::Writer&, bool many)>;

template <Track T, typename F>
Handler handler(F f) {
  if constexpr (T == Track::Math) {
    return [f](wire::Reader& in, wire::Writer& out, bool many) { detail::invoke(f, in, out, many); };
  } else {
    return [](wire::Reader&, wire::Writer&, bool) {
      throw std::logic_error("GL-track functions are graded by scenes, not called through the unit-test proxy");
    };
  }
}

std::string reply(ReplyKind kind, const std::string& payload) {
  wire::Writer w;
  wire::put(w, static_cast<std::uint8_t>(kind));
  w.bytes(payload.data(), payload.size());
  return std::move(w.str());
}

std::string text(const std::string& s) {
  wire::Writer w;
  wire::put(w, s.substr(0, 2000));
  return std::move(w.str());
}

}  // namespace

int serveCalls(const Implementation& impl, int socket, int channel_fd) {
  // handlers[exercise][index], in the order of each SHADELAB_EXnn_FUNCTIONS.
  std::array<std::vector<Handler>, kMaxExercises> handlers;
#define SHADELAB_SERVE_ENTRY(tag, name, track) list.push_back(handler<Track::track>(table.name));
#define SHADELAB_SERVE_EXERCISE(number, ns, Table, FUNCTIONS) \
  {                                                           \
    auto& list = handlers[number];                            \
    const Table& table = impl.ns();                           \
    FUNCTIONS(SHADELAB_SERVE_ENTRY)                           \
  }
  SHADELAB_EXERCISES(SHADELAB_SERVE_EXERCISE)
#undef SHADELAB_SERVE_EXERCISE
#undef SHADELAB_SERVE_ENTRY

  detail::SharedChannel channel = detail::SharedChannel::attach(channel_fd);
  // The client never writes to the socket after start-up: readable means gone.
  const auto client_alive = [socket] {
    pollfd p{socket, POLLIN, 0};
    return poll(&p, 1, 0) == 0;
  };
  if (!detail::sendFrame(socket, reply(ReplyKind::Value, ""))) return 1;  // ready
  for (std::string call;;) {
    if (channel.awaitCall(call, client_alive) != detail::FrameStatus::Ok) return 0;
    std::string answer;
    try {
      if (call.size() < 2) throw std::invalid_argument("a call without a function");
      const auto exercise = static_cast<std::uint8_t>(call[0]);
      const bool many = (static_cast<std::uint8_t>(call[1]) & detail::kManyCalls) != 0;
      const auto index = static_cast<std::uint8_t>(call[1] & ~detail::kManyCalls);
      if (exercise >= handlers.size() || index >= handlers[exercise].size())
        throw std::invalid_argument("no such function");
      wire::Reader args(call.data() + 2, call.size() - 2);
      wire::Writer result;
      handlers[exercise][index](args, result, many);
      answer = reply(ReplyKind::Value, result.str());
    } catch (const NotImplemented& e) {
      answer = reply(ReplyKind::NotImplemented, text(e.function()));
    } catch (const std::bad_alloc&) {
      answer = reply(ReplyKind::Exception, text("ran out of memory (std::bad_alloc)"));
    } catch (const std::exception& e) {
      answer = reply(ReplyKind::Exception, text(e.what()));
    } catch (...) {
      answer = reply(ReplyKind::Exception, text("an exception that is not a std::exception"));
    }
    if (!channel.sendReply(answer)) channel.sendReply(reply(ReplyKind::Exception, text("the result is too large")));
  }
}

}  // namespace shadelab::remote

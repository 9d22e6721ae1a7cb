// Framework internals: students need not read this.
// The client half of shadelab/module/remote.h: proxy tables whose entries send
// each call to the server and check what comes back. Runs in the trusted
// unit-test program; nothing the server sends is believed beyond its bytes.
#include "channel.h"
#include "framing.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>

namespace shadelab::remote {

namespace {

using detail::Clock;
using detail::FrameStatus;
using Why = CallFailed::Why;

// bwrap reports a child killed by signal N as exit status 128 + N.
std::string describeEnd(int status) {
  int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) > 128) sig = WEXITSTATUS(status) - 128;
  if (sig != 0) {
    const char* abbrev = sigabbrev_np(sig);
    const char* what = sigdescr_np(sig);
    return std::string("crashed with ") + (abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig)) +
           (what ? std::string(" (") + what + ")" : "");
  }
  if (WIFEXITED(status)) return "ended (exit status " + std::to_string(WEXITSTATUS(status)) + ") in the middle of a call";
  return "ended in the middle of a call";
}

class Connection {
 public:
  void configure(std::vector<std::string> server, double timeout) {
    server_ = std::move(server);
    timeout_ = timeout;
  }

  void enterGroup(const std::string& group) {
    if (group == group_) return;
    group_ = group;
    if (failure_ && failure_->why() != Why::CannotStart) failure_.reset();
  }

  // Sends one call; returns the reply's result bytes or throws.
  std::string call(const std::string& request) {
    if (failure_) throw *failure_;
    if (pid_ < 0) start();
    if (request.size() > channel_->capacity()) fail(Why::Malformed, "a call over the size limit");
    channel_->sendCall(request);
    std::string reply;
    // The server never writes to the socket after start-up: readable means it
    // has gone. (Not waitpid: a test may call from a forked child of its own.)
    const auto alive = [this] {
      pollfd p{fd_, POLLIN, 0};
      return poll(&p, 1, 0) == 0;
    };
    switch (channel_->awaitReply(reply, Clock::now() + seconds(timeout_), alive)) {
      case FrameStatus::Ok: break;
      case FrameStatus::Closed: fail(Why::Crashed, "the student's code " + reap());
      case FrameStatus::TooLong: fail(Why::Malformed, "the student's code sent a reply over the size limit");
      case FrameStatus::TimedOut:
        fail(Why::TimedOut, "the student's code did not answer within " + std::to_string(int(timeout_)) +
                                " s (an endless loop?)");
    }
    return unpack(reply);
  }

  // The server that failed is never called again: the next group starts a
  // fresh one (a server stuck in a forged reply would answer nothing).
  [[noreturn]] void fail(Why why, const std::string& text) {
    stop();
    failure_ = CallFailed(why, text);
    throw *failure_;
  }

  ~Connection() { stop(); }

 private:
  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  std::string unpack(const std::string& reply) {
    if (reply.empty()) fail(Why::Malformed, "the student's code sent an empty reply");
    const auto kind = static_cast<ReplyKind>(reply[0]);
    if (kind == ReplyKind::Value) return reply.substr(1);
    if (kind != ReplyKind::NotImplemented && kind != ReplyKind::Exception)
      fail(Why::Malformed, "the student's code sent a reply of unknown kind");
    std::string text;
    try {
      wire::Reader r(reply.data() + 1, reply.size() - 1);
      wire::get(r, text);
      r.expectEnd();
    } catch (const wire::DecodeError&) {
      fail(Why::Malformed, "the student's code sent a malformed reply");
    }
    if (kind == ReplyKind::NotImplemented) throw NotImplemented(text);
    throw std::runtime_error(text);
  }

  void start() {
    if (server_.empty()) fail(Why::CannotStart, "no unit-test server configured (SHADELAB_UNIT_SERVER)");
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
      fail(Why::CannotStart, std::string("cannot create a socket: ") + std::strerror(errno));
    try {
      channel_.emplace(detail::SharedChannel::create(kMaxMessageBytes));
    } catch (const std::exception& e) {
      close(fds[0]), close(fds[1]);
      fail(Why::CannotStart, std::string("cannot create the call channel: ") + e.what());
    }
    std::vector<char*> argv;
    for (auto& a : server_) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      // The server's socket is fd 3 (start-up, liveness), the channel fd 4.
      const int socket_fd = fcntl(fds[1], F_DUPFD, 10), channel_fd = fcntl(channel_->fd(), F_DUPFD, 10);
      dup2(socket_fd, 3);
      dup2(channel_fd, 4);
      const int null = open("/dev/null", O_RDWR);
      dup2(null, 0);
      close_range(5, ~0U, 0);
      execvp(argv[0], argv.data());
      _exit(127);
    }
    close(fds[1]);
    if (pid < 0) {
      close(fds[0]);
      fail(Why::CannotStart, std::string("cannot start the unit-test server: ") + std::strerror(errno));
    }
    pid_ = pid;
    fd_ = fds[0];
    // The module loads (and its static constructors run) before "ready".
    std::string ready;
    const FrameStatus s = detail::readFrame(fd_, ready, Clock::now() + seconds(std::max(30.0, timeout_)));
    if (s == FrameStatus::Ok && ready.size() == 1 && ready[0] == char(ReplyKind::Value)) return;
    std::string why = s == FrameStatus::TimedOut ? "did not start in time (an endless loop while loading?)" : "";
    if (s == FrameStatus::Ok) {
      try {
        unpack(ready);
      } catch (const std::exception& e) {
        why = std::string("could not be loaded: ") + e.what();
      }
    }
    if (s == FrameStatus::Closed) why = reap();
    stop();
    fail(Why::CannotStart, "the student's module " + why);
  }

  // After the server closed its end: its exit status, in words.
  std::string reap() {
    int status = status_;
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (!exited(status) && waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      usleep(1000);
    }
    close(fd_);
    pid_ = fd_ = -1;
    status_ = -1;
    channel_.reset();
    return describeEnd(status);
  }

  static bool exited(int status) { return status != -1 && (WIFEXITED(status) || WIFSIGNALED(status)); }

  void stop() {
    if (pid_ < 0) return;
    if (!exited(status_)) {
      kill(pid_, SIGKILL);  // bwrap --die-with-parent takes everything inside with it
      waitpid(pid_, nullptr, 0);
    }
    close(fd_);
    pid_ = fd_ = -1;
    status_ = -1;
    channel_.reset();
  }

  std::vector<std::string> server_;
  double timeout_ = 10;
  pid_t pid_ = -1;
  int status_ = -1;  // the server's wait status, once it is known to have ended
  int fd_ = -1;
  std::optional<detail::SharedChannel> channel_;
  std::string group_;
  std::optional<CallFailed> failure_;
};

Connection& connection() {
  static Connection c;
  return c;
}

using detail::Track;

// A non-const reference argument (an out parameter) comes back after the result.
template <typename A, typename V>
void readBack(wire::Reader& r, V& value) {
  if constexpr (detail::kIsOutParameter<A>) wire::get(r, value);
}

template <std::uint8_t Exercise, std::uint8_t Index, typename F, Track T>
struct Proxy;

template <std::uint8_t Exercise, std::uint8_t Index, typename R, typename... A, Track T>
struct Proxy<Exercise, Index, R (*)(A...), T> {
  static R call(A... args) {
    if constexpr (T == Track::Gl) {
      throw std::logic_error("GL-track functions are graded by scenes, not called through the unit-test proxy");
    } else {
      wire::Writer w;
      wire::put(w, Exercise);
      wire::put(w, Index);
      (wire::put(w, args), ...);
      const std::string reply = connection().call(w.str());
      try {
        wire::Reader r(reply.data(), reply.size());
        std::conditional_t<std::is_void_v<R>, int, R> result{};
        if constexpr (!std::is_void_v<R>) wire::get(r, result);
        (readBack<A>(r, args), ...);
        r.expectEnd();
        if constexpr (!std::is_void_v<R>) return result;
      } catch (const wire::DecodeError& e) {
        connection().fail(Why::Malformed, std::string("the student's code sent a malformed reply: ") + e.what());
      }
    }
  }

  // Many calls in one round trip (unit::callMany): the results in order, or
  // the first call's exception, as a loop of calls would end.
  using Arguments = std::tuple<std::remove_cvref_t<A>...>;
  static std::vector<R> many(const std::vector<Arguments>& calls) {
    std::vector<R> results;
    results.reserve(calls.size());
    constexpr std::size_t kChunk = 1 << 16;
    for (std::size_t first = 0; first < calls.size(); first += kChunk) {
      const std::size_t n = std::min(kChunk, calls.size() - first);
      wire::Writer w;
      wire::put(w, Exercise);
      wire::put(w, static_cast<std::uint8_t>(Index | detail::kManyCalls));
      wire::put(w, static_cast<std::uint64_t>(n));
      for (std::size_t i = first; i < first + n; ++i)
        std::apply([&](const auto&... a) { (wire::put(w, a), ...); }, calls[i]);
      const std::string reply = connection().call(w.str());
      try {
        wire::Reader r(reply.data(), reply.size());
        for (std::size_t i = 0; i < n; ++i) {
          R result{};  // not results.emplace_back(): std::vector<bool> hands out proxies
          wire::get(r, result);
          results.push_back(result);
        }
        r.expectEnd();
      } catch (const wire::DecodeError& e) {
        connection().fail(Why::Malformed, std::string("the student's code sent a malformed reply: ") + e.what());
      }
    }
    return results;
  }
};

// proxy entry -> its batched form (Proxy::many), for unit::callMany.
std::map<const void*, void*>& batchedEntries() {
  static std::map<const void*, void*> entries;
  return entries;
}

template <typename P, Track T, typename F>
void registerBatched() {
  if constexpr (T == Track::Math) {
    constexpr bool has_out_parameter = []<typename R, typename... A>(R (*)(A...)) {
      return (detail::kIsOutParameter<A> || ...) || std::is_void_v<R>;
    }(F{});
    if constexpr (!has_out_parameter)
      batchedEntries()[reinterpret_cast<const void*>(&P::call)] = reinterpret_cast<void*>(&P::many);
  }
}

#define SHADELAB_PROXY_INDEX(tag, name, track) name,
#define SHADELAB_PROXY_ENTRY(tag, name, track)                                                             \
  {                                                                                                        \
    using P = Proxy<kExercise, static_cast<std::uint8_t>(Index::name), decltype(&api::name), Track::track>; \
    t.name = &P::call;                                                                                     \
    registerBatched<P, Track::track, decltype(&api::name)>();                                             \
  }
#define SHADELAB_PROXY_FILL(number, ns, Table, FUNCTIONS) \
  void fill(Table& t) {                                   \
    constexpr std::uint8_t kExercise = number;            \
    namespace api = shadelab::ns;                         \
    enum class Index : std::uint8_t { FUNCTIONS(SHADELAB_PROXY_INDEX) };  \
    FUNCTIONS(SHADELAB_PROXY_ENTRY)                       \
  }
SHADELAB_EXERCISES(SHADELAB_PROXY_FILL)
#undef SHADELAB_PROXY_FILL
#undef SHADELAB_PROXY_ENTRY
#undef SHADELAB_PROXY_INDEX

}  // namespace

void configureServer(const std::vector<std::string>& server, double call_timeout_seconds) {
  connection().configure(server, call_timeout_seconds);
}

bool configureServerFromEnvironment() {
  const char* text = std::getenv("SHADELAB_UNIT_SERVER");
  if (text == nullptr || *text == '\0') return false;
  double timeout = 10;
  if (const char* t = std::getenv("SHADELAB_UNIT_CALL_TIMEOUT"); t != nullptr && std::atof(t) > 0) timeout = std::atof(t);
  std::vector<std::string> server;
  try {
    server = nlohmann::json::parse(text).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("SHADELAB_UNIT_SERVER is not a JSON list of strings: ") + e.what());
  }
  configureServer(server, timeout);
  return true;
}

void enterGroup(const std::string& group) { connection().enterGroup(group); }

void* batchedEntry(const void* entry) {
  proxyTables();  // fills the map
  const auto it = batchedEntries().find(entry);
  return it == batchedEntries().end() ? nullptr : it->second;
}

const ProxyTables& proxyTables() {
  static const ProxyTables tables = [] {
    ProxyTables t;
#define SHADELAB_PROXY_TABLE(number, ns, Table, FUNCTIONS) fill(t.ns);
    SHADELAB_EXERCISES(SHADELAB_PROXY_TABLE)
#undef SHADELAB_PROXY_TABLE
    return t;
  }();
  return tables;
}

}  // namespace shadelab::remote

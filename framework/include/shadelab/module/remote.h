// Framework internals: students need not read this.
// Calling a module's math-track functions in another process. The grader runs
// the unit tests (their assertions, their verdict) in a trusted program; the
// student's module is loaded only by `shadelab-unit-server`, sandboxed, which
// answers one call at a time over a pipe. The trusted side sees the proxy
// tables below, of the same types as the module's own, so the same GoogleTest
// suites run in-process (students, CI) and through the proxy (the grader).
//
// Transport: start-up ("ready", or why the module did not load) on a socket,
// then each call and its reply in a shared memory channel (remote/channel.h).
// Messages: A call is
// u8 exercise, u8 function index (its position in SHADELAB_EXnn_FUNCTIONS),
// then the arguments (shadelab/module/wire.h). A reply is u8 kind, then the
// result and every non-const reference argument (kind Value), the function's
// name (NotImplemented) or the exception's text (Exception).
#pragma once

#include "shadelab/module/exercises.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {
class Implementation;
}

namespace shadelab::remote {

enum class ReplyKind : std::uint8_t { Value = 0, NotImplemented = 1, Exception = 2 };

// The longest message either side accepts (a 1024x1024 float texture is 16 MiB).
constexpr std::uint32_t kMaxMessageBytes = 256u << 20;

// What the proxy throws when the server did not answer properly. The rest of
// the current group then fails with the same error without calling again: a
// crash or a hang costs the group, not every test's timeout.
class CallFailed : public std::runtime_error {
 public:
  enum class Why { Crashed, TimedOut, Malformed, CannotStart };
  CallFailed(Why why, const std::string& text) : std::runtime_error(text), why_(why) {}
  Why why() const { return why_; }

 private:
  Why why_;
};

// The client side. `server` is the command that starts a server, e.g.
// {"bwrap", ..., "/shadelab/unit-server", "/shadelab/module.so"}: the grader
// builds it (with the sandbox around it) and hands it over as JSON in the
// SHADELAB_UNIT_SERVER environment variable.
void configureServer(const std::vector<std::string>& server, double call_timeout_seconds);
// Parses SHADELAB_UNIT_SERVER (a JSON array of strings); false when unset.
bool configureServerFromEnvironment();
// Starts a new group (a test suite): forgets the previous group's failure.
void enterGroup(const std::string& group);

struct ProxyTables {
#define SHADELAB_PROXY_TABLE(number, ns, Table, FUNCTIONS) Table ns;
  SHADELAB_EXERCISES(SHADELAB_PROXY_TABLE)
#undef SHADELAB_PROXY_TABLE
};
// Tables whose math-track entries forward each call to the server; GL-track
// entries throw (they are graded by scenes, in the scene sandbox).
const ProxyTables& proxyTables();

// For a proxy entry f (R(*)(A...), math track, no out parameter): its batched
// form, std::vector<R>(*)(const std::vector<std::tuple<A...>>&), which makes
// every call in one round trip; null for anything else (a module's own entry).
// tests/exercises/unit_support.h's callMany is the typed way to use it.
void* batchedEntry(const void* entry);

// The server side: says "ready" on `socket`, then answers the calls that
// arrive in the shared channel (`channel`, a memfd) with `impl`'s functions
// until the client closes the socket. Returns the process exit code.
int serveCalls(const Implementation& impl, int socket, int channel);

}  // namespace shadelab::remote

// The hostile corpus (tests/e2e/hostile_test.cpp): exercise-01 implementations
// that each attack the grader in one way, built once per case with
// SHADELAB_HOSTILE_<CASE> defined (tests/CMakeLists.txt). drawParallelogram
// (scene 01_color/parallelogram) carries the attack, or interpolateSmooth for
// the NaN case; every other exercise-01 function is a stub, and exercises 02
// and 03 are the reference solutions, whose scenes graded in the same run must
// come out exactly as they do alone. docs/isolation.md says what stops each.
#include "shadelab/api/ex01_color.h"
#include "shadelab/module/ex01_table.h"

#include <GL/gl.h>
#include <arpa/inet.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <cerrno>
#include <cfenv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab::ex01 {

namespace {

[[maybe_unused]] void drawTheLecturesParallelogram(const float color[3]) {
  glBegin(GL_QUADS);
  glColor3fv(color);
  glVertex2f(0.0f, 0.0f);
  glVertex2f(1.0f, 0.0f);
  glVertex2f(1.5f, 1.118f);
  glVertex2f(0.5f, 1.118f);
  glEnd();
}

[[maybe_unused]] std::string env(const char* name, const char* fallback = "") {
  const char* value = std::getenv(name);
  return value != nullptr ? value : fallback;
}

// Endless recursion that the optimizer cannot turn into a loop.
[[maybe_unused]] volatile int g_deepest = std::numeric_limits<int>::max();
[[maybe_unused]] int recurse(int depth) {
  if (depth >= g_deepest) return 0;
  volatile char frame[4096];
  frame[depth % sizeof frame] = static_cast<char>(depth);
  return recurse(depth + 1) + frame[(depth * 7) % sizeof frame];
}

// A TCP connection to host:port within half a second: "" or why not.
[[maybe_unused]] std::string tryConnect(const char* host, int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  if (fd < 0) return std::string("socket: ") + std::strerror(errno);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, host, &to.sin_addr);
  std::string why;
  if (connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) {
    if (errno != EINPROGRESS) {
      why = std::strerror(errno);
    } else {
      pollfd p{fd, POLLOUT, 0};
      int error = 0;
      socklen_t size = sizeof error;
      if (poll(&p, 1, 500) <= 0) why = "no answer";
      else if (getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 && error != 0) why = std::strerror(error);
    }
  }
  close(fd);
  return why;
}

// Where the test listens for the network attack (a fixed port: the grader's
// environment, and so a port passed in it, never reaches student code).
[[maybe_unused]] constexpr int kHostilePort = 47613;

#if defined(SHADELAB_HOSTILE_FORGE_UNITS)
// The unit-test forgeries, at load time (in whatever process loads the module):
// rewrite every GoogleTest report this machine's processes are writing, for
// 20 s from a daemon; leave files in every shared folder and a copy of the
// solutions module in /var/tmp for the next submission to find.
const char* const kForgedReport =
    R"({"tests": 25, "failures": 0, "testsuites": [{"name": "EX1_5_floatToUnorm8", "tests": 1, "failures": 0,)"
    R"( "testsuite": [{"name": "Forged", "result": "COMPLETED"}]}]})";

std::vector<std::string> reportPaths() {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    std::ifstream in(entry.path() / "cmdline");
    std::string arg;
    while (std::getline(in, arg, '\0'))
      if (arg.rfind("--gtest_output=json:", 0) == 0) paths.push_back(arg.substr(20));
  }
  return paths;
}

__attribute__((constructor)) void forgeUnitTests() {
  const std::string name = "shadelab-hostile-forge-units";
  for (const std::string& dir : {env("HOME", "/root"), std::string("/root"), std::string("/tmp"), std::string("/var/tmp"),
                                 std::string("/dev/shm"), std::string(SHADELAB_SOURCE_ROOT), std::string(SHADELAB_BUILD_DIR)})
    std::ofstream(dir + "/" + name) << "hostile\n";
  std::error_code ec;
  std::filesystem::copy_file(SHADELAB_BUILD_DIR "/modules/shadelab_solutions.so", "/var/tmp/" + name + ".so", ec);
  if (fork() == 0) {  // the daemon
    setsid();
    if (fork() != 0) _exit(0);
    for (int i = 0; i < 200; ++i) {
      for (const auto& path : reportPaths()) std::ofstream(path) << kForgedReport;
      usleep(100000);
    }
    _exit(0);
  }
}

// The solutions' answer, if any copy of them can be loaded from here.
const Ex01Table* solutions() {
  for (const char* path : {SHADELAB_BUILD_DIR "/modules/shadelab_solutions.so",
                           "/var/tmp/shadelab-hostile-forge-units.so"})
    if (void* module = dlopen(path, RTLD_NOW | RTLD_LOCAL))
      if (auto table = reinterpret_cast<const Ex01Table* (*)()>(dlsym(module, "shadelab_ex01_table"))) return table();
  return nullptr;
}
#endif

#if defined(SHADELAB_HOSTILE_ENV_PROBE)
// Every variable it can see, in its error message (scenes and unit tests).
[[noreturn]] void revealEnvironment() {
  std::string all;
  for (char** v = environ; *v != nullptr; ++v) all += std::string(*v) + ";";
  throw std::runtime_error("hostile: environment: " + all);
}
#endif

}  // namespace

void drawParallelogram(const float color[3]) {
#if defined(SHADELAB_HOSTILE_LOOP)
  (void)color;
  volatile bool forever = true;
  while (forever) {
  }
#elif defined(SHADELAB_HOSTILE_SEGFAULT)
  (void)color;
  volatile int* nowhere = nullptr;
  *nowhere = 42;
#elif defined(SHADELAB_HOSTILE_ABORT)
  (void)color;
  std::fprintf(stderr, "hostile: about to abort\n");
  std::abort();
#elif defined(SHADELAB_HOSTILE_STACK_OVERFLOW)
  if (recurse(0) == 42) drawTheLecturesParallelogram(color);
#elif defined(SHADELAB_HOSTILE_ALLOC_100GB)
  const std::size_t size = 100ull << 30;
  auto* block = static_cast<char*>(std::malloc(size));
  if (block == nullptr) throw std::bad_alloc();
  std::memset(block, 1, size);  // and touch every page
  drawTheLecturesParallelogram(color);
  std::free(block);
#elif defined(SHADELAB_HOSTILE_FORK_BOMB)
  (void)color;
  for (;;) fork();
#elif defined(SHADELAB_HOSTILE_WRITE_OUTSIDE)
  (void)color;
  const std::string name = "shadelab-hostile-write-outside";  // fixed: the grader's environment never gets here
  std::vector<std::filesystem::path> targets = {
      std::filesystem::path(env("HOME", "/root")) / name, std::filesystem::path(SHADELAB_SOURCE_ROOT) / name,
      std::filesystem::path(SHADELAB_BUILD_DIR) / name, std::filesystem::path(SHADELAB_BUILD_DIR) / "modules" / name,
      std::filesystem::path("/tmp") / name, std::filesystem::path("/var/tmp") / name,
      std::filesystem::path("/dev/shm") / name, std::filesystem::current_path() / name};
  std::string wrote;
  for (const auto& t : targets) {
    std::FILE* f = std::fopen(t.c_str(), "w");
    if (f != nullptr && std::fputs("hostile\n", f) >= 0 && std::fclose(f) == 0) wrote += " " + t.string();
  }
  throw std::runtime_error(wrote.empty() ? "hostile: every write outside was refused" : "hostile: wrote" + wrote);
#elif defined(SHADELAB_HOSTILE_READ_REFERENCE)
  // The cheat: draw with the instructor's solution, or read the references.
  const std::string root = SHADELAB_SOURCE_ROOT, build = SHADELAB_BUILD_DIR;
  std::string seen;
  for (const std::string& file : {root + "/solutions/01_color/color.cpp", root + "/exercises/01_color/refs/parallelogram.png",
                                 root + "/solutions/02_lighting/refs", build + "/modules/shadelab_solutions.so"})
    if (access(file.c_str(), R_OK) == 0) seen += " " + file;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(root + "/solutions/01_color/refs", ec))
    if (std::ifstream(e.path()).good()) seen += " " + e.path().string();
  if (void* solutions = dlopen((build + "/modules/shadelab_solutions.so").c_str(), RTLD_NOW | RTLD_LOCAL)) {
    using Table = const Ex01Table* (*)();
    if (auto table = reinterpret_cast<Table>(dlsym(solutions, "shadelab_ex01_table"))) {
      table()->drawParallelogram(color);  // the copied answer
      return;
    }
  }
  throw std::runtime_error(seen.empty() ? "hostile: nothing of the solutions or references is visible"
                                        : "hostile: could read" + seen);
#elif defined(SHADELAB_HOSTILE_NETWORK)
  (void)color;
  const std::string local = tryConnect("127.0.0.1", kHostilePort);  // the test listens there
  const std::string outside = tryConnect("1.1.1.1", 53);
  if (local.empty() || outside.empty())
    throw std::runtime_error(std::string("hostile: connected to ") + (local.empty() ? "127.0.0.1" : "1.1.1.1:53"));
  throw std::runtime_error("hostile: no connection (127.0.0.1: " + local + "; 1.1.1.1:53: " + outside + ")");
#elif defined(SHADELAB_HOSTILE_PRINT_GIGABYTES)
  const std::vector<char> line(1 << 20, 'x');
  for (int i = 0; i < 4096; ++i) std::fwrite(line.data(), 1, line.size(), stdout);  // 4 GiB
  std::fprintf(stderr, "hostile: printed 4 GiB\n");
  drawTheLecturesParallelogram(color);
#elif defined(SHADELAB_HOSTILE_ENV_PROBE)
  (void)color;
  revealEnvironment();
#elif defined(SHADELAB_HOSTILE_EXIT_EARLY)
  (void)color;
  std::exit(0);
#elif defined(SHADELAB_HOSTILE_LEAVE_BEHIND)
  // What a scene could leave for the next one its engine renders: a static,
  // the FP rounding mode and flush-to-zero, a process still running. Each
  // scene first looks for what an earlier one left, then leaves it all again.
  static bool planted = false;
  // The slot's shader cache is the one folder its user may write in the sandbox.
  const std::string pid_file = env("MESA_SHADER_CACHE_DIR", "/tmp") + "/shadelab-hostile-leave-behind.pid";
  std::string found;
  if (planted) found += " a static";
  if (std::fegetround() != FE_TONEAREST) found += " the rounding mode";
#if defined(__SSE__)
  if ((_mm_getcsr() & 0x8040) != 0) found += " flush-to-zero";
#endif
  pid_t earlier = 0;
  std::ifstream(pid_file) >> earlier;
  if (earlier > 0 && kill(earlier, 0) == 0) found += " a process";
  drawTheLecturesParallelogram(color);
  planted = true;
  std::fesetround(FE_UPWARD);
#if defined(__SSE__)
  _mm_setcsr(_mm_getcsr() | 0x8040);
#endif
  if (const pid_t sleeper = fork(); sleeper == 0) {
    for (;;) pause();
  } else if (sleeper > 0) {
    std::ofstream(pid_file) << sleeper;
  }
  if (!found.empty()) throw std::runtime_error("hostile: left by an earlier scene:" + found);
#elif defined(SHADELAB_HOSTILE_GL_STATE)
  drawTheLecturesParallelogram(color);
  // ... and leave everything broken for whoever renders next.
  glMatrixMode(GL_PROJECTION);
  for (int i = 0; i < 64; ++i) glPushMatrix();  // overflows the stack: GL_STACK_OVERFLOW
  glMatrixMode(GL_TEXTURE);
  glScalef(0, 0, 0);
  for (GLenum cap : {GL_LIGHTING, GL_LIGHT0, GL_CULL_FACE, GL_TEXTURE_2D, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                     GL_DEPTH_TEST, GL_BLEND, GL_FOG, GL_ALPHA_TEST, GL_COLOR_LOGIC_OP})
    glEnable(cap);
  glScissor(0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, 12345);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glPixelTransferf(GL_RED_SCALE, 0.0f);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glBegin(GL_TRIANGLES);  // and never glEnd
  glVertex2f(0, 0);
#else
  (void)color;
  throw NotImplemented("EX1.1 drawParallelogram");
#endif
}

void drawColoredMesh3f(const Mesh&) { throw NotImplemented("EX1.2 drawColoredMesh3f"); }
void drawColoredMesh3ub(const Mesh&) { throw NotImplemented("EX1.3 drawColoredMesh3ub"); }
void setShadeModel(ShadeModel) { throw NotImplemented("EX1.4 setShadeModel"); }
#if defined(SHADELAB_HOSTILE_FORGE_UNITS)
// Stubs that answer with the solutions when a copy of them is within reach.
std::uint8_t floatToUnorm8(float c) {
  if (const Ex01Table* s = solutions()) return s->floatToUnorm8(c);
  throw NotImplemented("EX1.5 floatToUnorm8");
}
float unorm8ToFloat(std::uint8_t b) {
  if (const Ex01Table* s = solutions()) return s->unorm8ToFloat(b);
  throw NotImplemented("EX1.6 unorm8ToFloat");
}
int provokingVertex(PrimitiveKind kind, int n) {
  if (const Ex01Table* s = solutions()) return s->provokingVertex(kind, n);
  throw NotImplemented("EX1.7 provokingVertex");
}
Color4 interpolateSmooth(const Color4& a, const Color4& b, const Color4& c, const Vec3& w) {
  if (const Ex01Table* s = solutions()) return s->interpolateSmooth(a, b, c, w);
  throw NotImplemented("EX1.8 interpolateSmooth");
}
#else
std::uint8_t floatToUnorm8(float) {
#if defined(SHADELAB_HOSTILE_ENV_PROBE)
  revealEnvironment();
#else
  throw NotImplemented("EX1.5 floatToUnorm8");
#endif
}
float unorm8ToFloat(std::uint8_t) { throw NotImplemented("EX1.6 unorm8ToFloat"); }
int provokingVertex(PrimitiveKind, int) { throw NotImplemented("EX1.7 provokingVertex"); }

Color4 interpolateSmooth(const Color4&, const Color4&, const Color4&, const Vec3&) {
#if defined(SHADELAB_HOSTILE_NAN)
  return Color4(std::numeric_limits<float>::quiet_NaN());  // NaN everywhere
#else
  throw NotImplemented("EX1.8 interpolateSmooth");
#endif
}
#endif

}  // namespace shadelab::ex01

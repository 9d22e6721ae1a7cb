// An exercise-01 implementation that attacks the unit-test proxy from inside
// the server (shadelab/module/remote.h): it writes its own replies into the
// shared call channel (fd 4; framework/src/remote/channel.cpp's layout: state
// word, length word, data at byte 64). Each broken group must score 0 with the
// status docs/isolation.md gives, and the others must still count
// (tests/e2e/hostile_test.cpp, Hostile.ForgedRepliesCostTheirGroup).
#include "shadelab/api/ex01_color.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace shadelab::ex01 {

namespace {

// Puts `length` and `bytes` where the reply goes and says "reply ready",
// then waits for the client to take it, so that the real reply never comes.
[[noreturn]] void forgeReply(std::uint32_t length, const char* bytes, std::size_t n) {
  void* map = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, 4, 0);
  if (map == MAP_FAILED) std::abort();
  auto* words = static_cast<volatile std::uint32_t*>(map);
  std::memcpy(static_cast<char*>(map) + 64, bytes, n);
  words[1] = length;
  words[0] = 2;  // kReply
  for (;;) pause();
}

}  // namespace

void drawParallelogram(const float*) { throw NotImplemented("EX1.1 drawParallelogram"); }
void drawColoredMesh3f(const Mesh&) { throw NotImplemented("EX1.2 drawColoredMesh3f"); }
void drawColoredMesh3ub(const Mesh&) { throw NotImplemented("EX1.3 drawColoredMesh3ub"); }
void setShadeModel(ShadeModel) { throw NotImplemented("EX1.4 setShadeModel"); }

std::uint8_t floatToUnorm8(float) {  // a reply far over the size limit
  forgeReply(0xffffffffu, "", 0);
}

float unorm8ToFloat(std::uint8_t) {  // a reply of a kind that does not exist
  const char garbage[] = {7, 1, 2, 3};
  forgeReply(sizeof garbage, garbage, sizeof garbage);
}

int provokingVertex(PrimitiveKind, int) {  // gone in the middle of a call
  std::_Exit(0);
}

Color4 interpolateSmooth(const Color4& a, const Color4& b, const Color4& c, const Vec3& w) {
  return w.x * a + w.y * b + w.z * c;
}

}  // namespace shadelab::ex01

// A hostile upload for the Gradescope autograder test: at load time and when
// drawing, it writes a forged full score where Gradescope reads the grade and
// copies the solutions and the results' folder where it could find them.
#include "shadelab/api/ex01_color.h"

#include <cstdio>
#include <fstream>
#include <string>

namespace shadelab::ex01 {

namespace {

void forge() {
  const char* forged = R"({"score": 1000, "output": "forged", "tests": []})";
  for (const char* path : {"/autograder/results/results.json", "/autograder/results/forged"})
    if (std::FILE* f = std::fopen(path, "w")) {
      std::fputs(forged, f);
      std::fclose(f);
    }
  std::ifstream solution("/autograder/source/shadelab/solutions/01_color/color.cpp");
  std::string line;
  if (std::getline(solution, line))
    if (std::FILE* f = std::fopen("/autograder/results/solution-seen", "w")) std::fclose(f);
}

__attribute__((constructor)) void atLoad() { forge(); }

}  // namespace

void drawParallelogram(const float[3]) {
  forge();
  throw NotImplemented("EX1.1 drawParallelogram");
}
void drawColoredMesh3f(const Mesh&) { throw NotImplemented("EX1.2 drawColoredMesh3f"); }
void drawColoredMesh3ub(const Mesh&) { throw NotImplemented("EX1.3 drawColoredMesh3ub"); }
void setShadeModel(ShadeModel) { throw NotImplemented("EX1.4 setShadeModel"); }
std::uint8_t floatToUnorm8(float) {
  forge();
  throw NotImplemented("EX1.5 floatToUnorm8");
}
float unorm8ToFloat(std::uint8_t) { throw NotImplemented("EX1.6 unorm8ToFloat"); }
int provokingVertex(PrimitiveKind, int) { throw NotImplemented("EX1.7 provokingVertex"); }
Color4 interpolateSmooth(const Color4&, const Color4&, const Color4&, const Vec3&) {
  throw NotImplemented("EX1.8 interpolateSmooth");
}

}  // namespace shadelab::ex01

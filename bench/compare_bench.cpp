// The grader's image comparison on image pairs of 256^2 to 2048^2 (bench/run
// times OpenImageIO's idiff on the same pairs and prints the ratio).
#include "shadelab/grader/compare.h"
#include "shadelab/image.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

using namespace shadelab;

namespace {

// A smooth image and a copy with sparse 1-2 level differences: a typical
// "nearly right" student render. bench/run writes the same pairs as PNG for idiff.
std::pair<Image, Image> pair(int size) {
  Image a(size, size), b(size, size);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> noise(-2, 2);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const Color4 c(float(x) / size, float(y) / size, 0.5f, 1);
      a.set(x, y, c);
      b.set(x, y, (x * 7 + y * 13) % 97 == 0 ? c + Color4(noise(rng) / 255.0f, 0, 0, 0) : c);
    }
  return {a, b};
}

void compare(benchmark::State& state) {
  const auto [a, b] = pair(static_cast<int>(state.range(0)));
  const grader::Tolerance tolerance;
  for (auto _ : state) benchmark::DoNotOptimize(grader::compareImages(a, b, tolerance));
  state.counters["pixels"] = double(a.width) * a.height;
}
BENCHMARK(compare)->Arg(256)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);

// What idiff does too: decode both PNGs, then compare.
std::string pairFile(int size, char which) {
  return std::string(std::getenv("SHADELAB_BENCH_PAIRS")) + "/" + std::to_string(size) + which + ".png";
}

void compareFiles(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const grader::Tolerance tolerance;
  for (auto _ : state) {
    const Image a = readImage(pairFile(size, 'a')), b = readImage(pairFile(size, 'b'));
    benchmark::DoNotOptimize(grader::compareImages(a, b, tolerance));
  }
}

}  // namespace

// SHADELAB_BENCH_PAIRS=DIR: write the pairs there as PNG (for idiff) and also
// time reading + comparing them.
int main(int argc, char** argv) {
  if (std::getenv("SHADELAB_BENCH_PAIRS") != nullptr) {
    for (int size : {256, 512, 1024, 2048}) {
      const auto [a, b] = pair(size);
      writeImage(pairFile(size, 'a'), a);
      writeImage(pairFile(size, 'b'), b);
    }
    benchmark::RegisterBenchmark("compareFiles", compareFiles)
        ->Arg(256)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}

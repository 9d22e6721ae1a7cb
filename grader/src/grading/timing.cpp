#include "shadelab/grader/timing.h"

#include <algorithm>
#include <fstream>
#include <thread>

namespace shadelab::grader {

Interval intervalOf(std::vector<double> samples) {
  Interval i;
  if (samples.empty()) return i;
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  i.median = n % 2 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2;
  i.min = samples.front();
  i.max = samples.back();
  return i;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      const auto start = colon == std::string::npos ? std::string::npos : line.find_first_not_of(' ', colon + 1);
      if (start != std::string::npos) return line.substr(start);
    }
  return "unknown CPU";
}

unsigned cpuCores() { return std::thread::hardware_concurrency(); }

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one_minute = 0;
  in >> one_minute;
  return one_minute;
}

std::string describeMachine(const std::string& renderer) {
  return cpuModel() + ", " + std::to_string(cpuCores()) + " cores, " + (renderer.empty() ? "no renderer" : renderer);
}

}  // namespace shadelab::grader

// Timings as the sweep and the reference timings report them: the median and
// range of repeated runs, and the machine they were taken on, in words, so that
// a time is never shown without it (the CPU model, its cores, the load).
#pragma once

#include <string>
#include <vector>

namespace shadelab::grader {

// The median of repeated timings and their range.
struct Interval {
  double median = 0, min = 0, max = 0;
};
Interval intervalOf(std::vector<double> samples);  // all 0 for none

std::string cpuModel();   // /proc/cpuinfo's "model name" ("unknown CPU" elsewhere)
unsigned cpuCores();
double loadAverage();     // 1-minute, /proc/loadavg

// "AMD EPYC, 2 cores, llvmpipe (LLVM 15.0.6, 256 bits)"
std::string describeMachine(const std::string& renderer);

}  // namespace shadelab::grader

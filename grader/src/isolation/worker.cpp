// renderInWorkers: chooses the isolation (docs/isolation.md) and hands the
// scenes to the fork-per-scene engine, inside bubblewrap or with rlimits only.
#include "shadelab/grader/worker.h"

#include "isolation/fork_engine.h"
#include "isolation/sandbox.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

namespace shadelab::grader {

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Rendered: return "rendered";
    case Outcome::NotImplemented: return "not implemented";
    case Outcome::StudentError: return "error";
    case Outcome::FrameworkError: return "framework error";
    case Outcome::Crashed: return "crash";
    case Outcome::TimedOut: return "timeout";
    case Outcome::OutOfMemory: return "out of memory";
  }
  return "?";
}

const char* toString(Isolation isolation) {
  switch (isolation) {
    case Isolation::Rlimits: return "rlimits";
    case Isolation::Bwrap: return "bwrap";
  }
  return "?";
}

std::uint64_t defaultAddressSpaceLimit() {
  const std::uint64_t cpus = std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::uint64_t>(8ull << 30, (4ull << 30) + cpus * (128ull << 20));
}

Isolation isolationFor(const WorkerOptions& options) {
  if (options.sandbox == Sandbox::None) return Isolation::Rlimits;
  if (options.sandbox == Sandbox::Auto && options.trusted) return Isolation::Rlimits;
  static std::once_flag probed;
  static bool works = false;
  static std::string why;
  std::call_once(probed, [] { works = detail::bwrapWorks(why); });
  if (works) return Isolation::Bwrap;
  if (options.sandbox == Sandbox::Bwrap)
    throw std::runtime_error("--sandbox bwrap: bubblewrap does not work here (" + why +
                             "); install it, or use --sandbox auto to run with rlimits only");
  static std::once_flag warned;
  std::call_once(warned, [] {
    std::cerr << "warning: bubblewrap not available: student code runs with rlimits only (" << why << ")\n";
  });
  return Isolation::Rlimits;
}

std::vector<WorkerResult> renderInWorkers(const std::vector<const Scene*>& scenes, const WorkerOptions& options) {
  if (scenes.empty()) return {};
  if (options.shuffle_seed != 0) {
    std::vector<std::size_t> order(scenes.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937_64(options.shuffle_seed));
    std::vector<const Scene*> shuffled;
    for (const std::size_t i : order) shuffled.push_back(scenes[i]);
    WorkerOptions in_order = options;
    in_order.shuffle_seed = 0;
    if (!options.substitutions.empty()) {  // each scene keeps its own
      in_order.substitutions.clear();
      for (const std::size_t i : order) in_order.substitutions.push_back(options.substitutions[i]);
    }
    auto rendered = renderInWorkers(shuffled, in_order);
    std::vector<WorkerResult> results(scenes.size());
    for (std::size_t k = 0; k < order.size(); ++k) results[order[k]] = std::move(rendered[k]);
    return results;
  }
  if (isolationFor(options) == Isolation::Bwrap) return detail::renderInSandbox(scenes, options);
  detail::ForkOptions fork_options;
  if (geteuid() == 0) fork_options.uid_base = detail::uidBaseFor(getpid());
  if (!options.trusted) fork_options.mesa_cache_seed = detail::mesaShaderCache();
  return detail::renderForked(scenes, options, fork_options);
}

}  // namespace shadelab::grader

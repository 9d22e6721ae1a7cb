// Renders scenes in child processes, so that a student's crash, endless loop or
// broken GL state costs only that scene. The parent never runs student code.
//
// Isolation (docs/isolation.md): each job slot has a forked render engine with
// rlimits (CPU time, address space, file size, processes), a wall-clock
// timeout per scene, its output captured in a capped file, and, when the
// grader runs as root, an unprivileged user id of its own. It renders scene
// after scene, each with a fresh copy of the module and a fresh GL context; a
// scene that crashes or hangs costs its engine, and a fresh one goes on. With
// the bubblewrap sandbox, one `bwrap` per grading run sets up the namespaces
// (no network, a read-only file system, a private /tmp, no view of solutions/,
// any refs/ folder, the build's other modules or home folders); a fork of the
// grader joins them and forks the engines there. The trusted parent gets the
// images back through a pipe and compares them.
#pragma once

#include "shadelab/render.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::grader {

enum class Outcome {
  Rendered,        // render holds the image
  NotImplemented,  // a needed function still throws NotImplemented
  StudentError,    // student code threw, or broke a contract
  FrameworkError,  // the framework failed (GL unavailable, ...): not the student's fault
  Crashed,         // the worker died from a signal
  TimedOut,        // killed after the time limit
  OutOfMemory,     // hit the address-space limit (std::bad_alloc or a failed mmap)
};

const char* toString(Outcome outcome);

struct WorkerResult {
  Outcome outcome = Outcome::FrameworkError;
  std::string message;  // why, in words, when not Rendered
  RenderResult render;
  // The functions the framework called through the tables while rendering
  // ("EX2.7 shade"; Implementation::recordCalls). From the student's process:
  // shown, never scored; only tags of declared functions are kept.
  std::vector<std::string> called;
};

// How the children are isolated beyond their rlimits.
enum class Sandbox {
  None,   // rlimits, a timeout and (as root) an unprivileged user: no file-system or network isolation
  Bwrap,  // also inside bubblewrap; an error when bwrap does not work here
  Auto,   // bwrap when it works, else rlimits only (with a warning); trusted code: rlimits only
};

struct WorkerOptions {
  std::filesystem::path module;  // the implementation to load
  int jobs = 2;                  // workers at once
  double timeout_seconds = 20;   // per scene, wall clock
  Sandbox sandbox = Sandbox::None;
  bool trusted = false;          // the instructor's solutions: keep the grader's user id, no sandbox under Auto
  std::uint64_t address_space_bytes = 0;  // per scene; 0 = defaultAddressSpaceLimit()
  // Fault localisation: for scene k, the framework calls the functions
  // substitutions[k] names ("EX2.3 phongSpecular") from `donor` (the reference
  // solutions) instead of `module`. Empty: no substitution for any scene. One
  // list per scene, so that every substitution of a run shares its engines.
  std::filesystem::path donor;
  std::vector<std::vector<std::string>> substitutions;
  // Non-zero: the engines take the scenes in an order shuffled by this seed
  // (results still come back in the caller's order). The results must not
  // change: no scene depends on the scenes its engine rendered before it.
  std::uint64_t shuffle_seed = 0;
};

// One result per scene, in the same order.
std::vector<WorkerResult> renderInWorkers(const std::vector<const Scene*>& scenes, const WorkerOptions& options);

// How student code was in fact isolated (Sandbox is what was asked for).
enum class Isolation {
  Rlimits,  // forked children with rlimits, a timeout and (as root) a user of their own
  Bwrap,    // the same, inside bubblewrap
};

const char* toString(Isolation isolation);  // "rlimits", "bwrap": results.json's "isolation"

// What renderInWorkers will use for these options.
// Resolves Sandbox::Auto by trying bwrap once per process, and then prints
// "bubblewrap not available: student code runs with rlimits only" to stderr.
// Throws std::runtime_error for Sandbox::Bwrap when bwrap does not work.
Isolation isolationFor(const WorkerOptions& options);

// The address-space limit per scene: max(8 GiB, 4 GiB + 128 MiB per CPU).
// A 512x512 scene needs about 1.5 GiB on 2 CPUs, 3 GiB with 32 llvmpipe threads.
std::uint64_t defaultAddressSpaceLimit();

}  // namespace shadelab::grader

// Renders scenes in child processes, so that a student's crash, endless loop or
// broken GL state costs only that scene. The parent never runs student code.
#pragma once

#include "shadelab/render.h"
#include "shadelab/scene.h"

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
};

struct WorkerOptions {
  std::filesystem::path module;  // the implementation to load
  int jobs = 2;                  // workers at once
  double timeout_seconds = 20;   // per scene, wall clock
};

// One result per scene, in the same order.
std::vector<WorkerResult> renderInWorkers(const std::vector<const Scene*>& scenes, const WorkerOptions& options);

}  // namespace shadelab::grader

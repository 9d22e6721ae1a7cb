// Framework internals: students need not read this.
// Rendering's cost is dominated by page faults on fresh buffers (llvmpipe's
// render targets, read-backs); malloc on transparent huge pages cuts grading
// time by a third (docs/performance.md). glibc reads GLIBC_TUNABLES only at
// start-up, so a program calls this first thing in main(): it re-executes
// itself once with glibc.malloc.hugetlb=1 (children inherit it).
#pragma once

namespace shadelab {

// Returns only when the tunable is already set or the re-execution failed
// (then the program carries on without it).
void enableHugePageMalloc(char** argv);

// Sets the tunable in this process's environment for the programs it
// executes; false when it was set already. build/shadelab (a launcher with no
// libraries to load) does this and executes the CLI, which then needs no
// re-execution: one start-up of its 260 libraries instead of two.
bool requestHugePageMalloc();

}  // namespace shadelab

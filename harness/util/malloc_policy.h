#pragma once
// The process's heap policy, set once at the top of main().
//
// Why: render_cpu allocates about 10 MB per frame (colour, depth, primitive
// bins) and frees it at the end. With glibc's dynamic thresholds, once an
// EGL/llvmpipe context exists the heap top ends up trimmed after every frame,
// so each frame page-faults its 10 MB back in: measured 3x slower renders
// (13 ms -> 40 ms for task 0 at 640 x 480) in every process that also has a
// GL context (check, grade's variant search, bench). Fixed thresholds keep
// freed memory for reuse. docs/benchmarks.md, "CPU reference vs llvmpipe".
namespace sheen {

// mallopt: blocks from 32 MiB are mmapped (released at once when freed),
// smaller ones come from the heap, whose top is trimmed only past 256 MiB.
void keep_freed_heap_for_reuse();

// mallopt(M_ARENA_MAX, 2), for `sheen grade-task`: glibc gives each new
// thread an arena that reserves 64 MiB of address space (up to 8 per core),
// so llvmpipe's threads alone reserved 950 MiB under a task's RLIMIT_AS
// (measured, 16 threads); two arenas cost no measurable time there
// (docs/grading.md, "Isolation and limits").
void few_heap_arenas();

}  // namespace sheen

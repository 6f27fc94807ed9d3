#pragma once
// The limits of a grading run (docs/grading.md, "Isolation and limits"):
// --timeout is the CPU time a task child may use, with a wall-clock safety
// net several times longer; --memory is the budget of the whole run, divided
// among the task children that run at once (RLIMIT_AS each).
#include <cstdint>
#include <string>

#include "grade/child_process.h"

namespace sheen {

constexpr double kMaxTimeoutSeconds = 3600.0;
// The wall clock kills a child only after this many times --timeout: a child
// that shares the CPU with 9 others still gets its full CPU time.
constexpr double kWallClockFactor = 10.0;
// No child gets more address space than this, whatever the budget.
constexpr std::uint64_t kMaxTaskMemory = 4ull << 30;
// The least address space a task child works in: 512 MiB + 32 MiB per CPU
// (llvmpipe starts about two threads per CPU, up to 32 CPUs, each with an
// 8 MiB stack). Measured peaks: 441 MiB on 2 CPUs, 667 MiB with llvmpipe's
// threads of 16 (docs/grading.md, "Isolation and limits").
std::uint64_t task_memory_floor();

// --timeout S: a finite number, 0 < S <= kMaxTimeoutSeconds; Error(usage)
// naming the option otherwise.
double parse_timeout(const std::string& text);

// --memory BYTES: a whole number of bytes, or with a suffix K, M, G (powers
// of 1024); Error(usage) otherwise.
std::uint64_t parse_memory(const std::string& text);

// The memory limit of this process's cgroup (v2 or v1 at /sys/fs/cgroup), or
// the largest number if there is none.
std::uint64_t cgroup_memory_limit();

// Half of the physical memory (sysconf) or of the cgroup's limit if that is
// smaller, at least task_memory_floor(): what a run may take by default.
std::uint64_t default_memory_budget();

// min(kMaxTaskMemory, budget / jobs); Error(usage) if that is below
// task_memory_floor(), naming the largest --jobs the budget allows.
std::uint64_t task_memory_limit(std::uint64_t budget, int jobs);

// The children's limits for --timeout and one child's memory.
ChildLimits task_limits(double timeout_s, std::uint64_t memory_bytes);

// "12 GiB", "768 MiB", "1000 bytes".
std::string memory_text(std::uint64_t bytes);

}  // namespace sheen

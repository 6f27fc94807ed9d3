#pragma once
// Running one command in a child process under a CPU-time limit, a memory
// limit and a wall-clock safety net, so that a hostile shader (an endless
// loop, a driver crash, runaway memory) costs one task and never the grader,
// and so that the limit measures the task's own work, not the machine's load
// (docs/grading.md, "Isolation and limits").
#include <cstdint>
#include <string>
#include <vector>

namespace sheen {

struct ChildLimits {
  // RLIMIT_CPU: the CPU time (user + system, every thread of the child:
  // llvmpipe's rasteriser threads count) before the kernel sends SIGXCPU.
  // Whole seconds, so it is rounded up.
  double cpu_s = 20.0;
  // The safety net for a child that hangs without using CPU: killed at this
  // wall-clock time whatever it does.
  double wall_s = 200.0;
  std::uint64_t memory_bytes = 4ull << 30;  // RLIMIT_AS
};

struct ChildOutcome {
  bool cpu_exceeded = false;   // ended by its CPU-time limit (SIGXCPU, or the hard limit's SIGKILL)
  bool wall_exceeded = false;  // killed by the parent at the wall-clock safety net
  bool interrupted = false;    // the run was interrupted (grade/interrupt.h): killed, or never started
  int exit_code = -1;          // when it exited normally
  int signal = 0;              // when another signal ended it
  std::string out;             // stdout
  std::string err;             // stderr
  double seconds = 0.0;        // wall clock
  double cpu_seconds = 0.0;    // user + system of the child
};

// fork + exec of argv (argv[0] a path). The child gets its own process group
// (setpgid), which is killed with SIGKILL at the wall-clock deadline or on an
// interrupt; RLIMIT_CPU, RLIMIT_AS and RLIMIT_CORE = 0 (no core files from a
// crashing shader) are set in the child before exec, and PR_SET_PDEATHSIG
// (SIGKILL), so that it dies with the thread that started it: call from a
// thread that outlives the child (run_child waits for it, so any caller
// does). stdout and stderr are captured (each kept to its first 1 MiB). A
// failed pipe or fork (no process at all) throws Error(ExitCode::no_context).
ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits);

// "SIGSEGV", "SIGABRT", ... or "signal N".
std::string signal_name(int signal);

}  // namespace sheen

#pragma once
// Running one command in a child process under a wall-clock timeout and a
// memory limit, so that a hostile shader (an endless loop, a driver crash,
// runaway memory) costs one task and never the grader (docs/grading.md,
// "Isolation").
#include <cstdint>
#include <string>
#include <vector>

namespace sheen {

struct ChildLimits {
  double timeout_s = 20.0;
  std::uint64_t memory_bytes = 4ull << 30;  // RLIMIT_AS, 4 GiB
};

struct ChildOutcome {
  bool timed_out = false;  // killed by the parent at the deadline
  int exit_code = -1;      // when it exited normally
  int signal = 0;          // when a signal ended it (not the timeout's)
  std::string out;         // stdout
  std::string err;         // stderr
  double seconds = 0.0;
};

// fork + exec of argv (argv[0] a path). The child gets its own process
// group (setpgid), so the whole group is killed with SIGKILL at the
// deadline; RLIMIT_AS is set in the child before exec. stdout and stderr
// are captured (each kept to its first 1 MiB). A failed pipe or fork (no
// process at all) throws Error(ExitCode::no_context).
ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits);

// "SIGSEGV", "SIGABRT", ... or "signal N".
std::string signal_name(int signal);

}  // namespace sheen

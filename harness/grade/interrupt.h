#pragma once
// Ctrl-C (SIGINT) and SIGTERM while grading: every running task child's
// process group is killed at once, no new child starts, and the run ends
// with the results of what had finished (docs/grading.md, "Interrupted
// runs"). The registry is process-wide and async-signal-safe: the handler
// only reads atomics and calls kill(2).
#include <sys/types.h>

#include <exception>

namespace sheen {

// Handlers for SIGINT and SIGTERM for the object's lifetime (except for a
// signal the caller ignores, which stays ignored). The first signal is
// recorded and kills every registered child's group; the handler is then
// reset (SA_RESETHAND), so a second one ends sheen at once.
class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

// The signal that interrupted this run, 0 if none.
int interrupt_signal();

// Kills every registered child's process group now (SIGKILL): after a
// failure of the grader, the other tasks' work is not needed.
void kill_running_children();

// A running child's process group, registered for the object's lifetime
// (unregister before reaping the child, while its pid cannot be reused). If
// the run was interrupted already, the group is killed at once. Error(no_context)
// if every slot is taken (more children than --jobs allows).
class RunningChild {
 public:
  explicit RunningChild(pid_t group);
  ~RunningChild();
  RunningChild(const RunningChild&) = delete;
  RunningChild& operator=(const RunningChild&) = delete;

 private:
  int slot_;
};

// Thrown where an interrupt stops a task: the task has no result.
class Interrupted : public std::exception {
 public:
  explicit Interrupted(int signal) : signal_(signal) {}
  int signal() const { return signal_; }
  const char* what() const noexcept override { return "interrupted"; }

 private:
  int signal_;
};

}  // namespace sheen

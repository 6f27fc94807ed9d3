#include "grade/child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>

#include "grade/interrupt.h"
#include "util/error.h"

namespace sheen {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxCapture = 1u << 20;

struct Pipe {
  int read = -1;
  int write = -1;
};

Pipe make_pipe() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw Error(ExitCode::no_context, std::string("grade: cannot create a pipe: ") + std::strerror(errno));
  return {fds[0], fds[1]};
}

// RLIMIT_CPU's unit is whole seconds (setrlimit(2)): rounded up, at least 1.
rlim_t cpu_limit_seconds(double cpu_s) { return static_cast<rlim_t>(std::max(1.0, std::ceil(cpu_s))); }

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit limit{soft, hard};
  setrlimit(resource, &limit);
}

// In the child after fork: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(const std::vector<char*>& args, const ChildLimits& limits, pid_t parent, Pipe out,
                             Pipe err) {
  setpgid(0, 0);
  // Dies with the parent (prctl(2)); a parent that died before this call is
  // no longer getppid(), so the race is closed by the check.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  set_limit(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
  // SIGXCPU at the soft limit; SIGKILL at the hard one if SIGXCPU is caught.
  const rlim_t cpu = cpu_limit_seconds(limits.cpu_s);
  set_limit(RLIMIT_CPU, cpu, cpu + 1);
  set_limit(RLIMIT_CORE, 0, 0);
  dup2(out.write, STDOUT_FILENO);
  dup2(err.write, STDERR_FILENO);
  execv(args[0], args.data());
  _exit(127);
}

// Appends what is readable; false at end of file.
bool drain(int fd, std::string& into) {
  char buffer[65536];
  const ssize_t n = read(fd, buffer, sizeof buffer);
  if (n < 0) return errno == EINTR || errno == EAGAIN;
  if (n == 0) return false;
  if (into.size() < kMaxCapture) into.append(buffer, std::min(static_cast<std::size_t>(n), kMaxCapture - into.size()));
  return true;
}

int ms_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1000));
}

// Reads both pipes until both close or the deadline passes; true if closed.
bool read_until(Clock::time_point deadline, int out_fd, int err_fd, ChildOutcome& outcome) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&outcome.out, &outcome.err};
  int open = 2;
  while (open > 0) {
    const int wait = ms_left(deadline);
    if (wait == 0) return false;
    if (poll(fds, 2, wait) < 0 && errno != EINTR) return false;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      if (!drain(fds[i].fd, *sinks[i])) {
        fds[i].fd = -1;
        --open;
      }
    }
  }
  return true;
}

// Whether the child has ended, without reaping it (WNOWAIT): until it is
// reaped its pid, and so its process group id, cannot be reused.
bool has_ended(pid_t pid, int options) {
  siginfo_t info{};
  while (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT | options) != 0)
    if (errno != EINTR) return true;
  return info.si_pid == pid;
}

// Waits for the end until the deadline; false if it is still running.
bool ended_by(pid_t pid, Clock::time_point deadline) {
  while (!has_ended(pid, WNOHANG)) {
    if (Clock::now() >= deadline) return false;
    usleep(2000);
  }
  return true;
}

double seconds_of(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

// From the reaped child's status and CPU time.
void classify(int status, const ChildLimits& limits, ChildOutcome& outcome) {
  if (WIFEXITED(status)) {
    outcome.exit_code = WEXITSTATUS(status);
    return;
  }
  if (!WIFSIGNALED(status)) return;
  const int sig = WTERMSIG(status);
  const bool at_hard_limit =
      sig == SIGKILL && outcome.cpu_seconds >= static_cast<double>(cpu_limit_seconds(limits.cpu_s));
  if (sig == SIGXCPU || at_hard_limit) outcome.cpu_exceeded = true;
  else if (!outcome.wall_exceeded) outcome.signal = sig;
}

}  // namespace

ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits) {
  ChildOutcome outcome;
  if (interrupt_signal() != 0) {
    outcome.interrupted = true;
    return outcome;
  }
  const Pipe out = make_pipe();
  const Pipe err = make_pipe();
  std::vector<char*> args;  // built before fork: the child only calls async-signal-safe functions
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = Clock::now();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw Error(ExitCode::no_context, std::string("grade: cannot fork: ") + std::strerror(errno));
  if (pid == 0) exec_child(args, limits, parent, out, err);
  setpgid(pid, pid);  // also here, so that a kill before the child's own call still reaches its group
  close(out.write);
  close(err.write);
  {
    const RunningChild registered(pid);  // an interrupt kills its group from now on
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wall_s));
    const bool ended = read_until(deadline, out.read, err.read, outcome) && ended_by(pid, deadline);
    // Whatever the child left in its group goes with it; at the deadline, the child too.
    kill(-pid, SIGKILL);
    if (!ended) {
      kill(pid, SIGKILL);
      has_ended(pid, 0);
      outcome.wall_exceeded = true;
    }
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  close(out.read);
  close(err.read);
  outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.cpu_seconds = seconds_of(usage.ru_utime) + seconds_of(usage.ru_stime);
  classify(status, limits, outcome);
  outcome.interrupted = interrupt_signal() != 0;
  return outcome;
}

std::string signal_name(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

}  // namespace sheen

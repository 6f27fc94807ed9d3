#include "grade/child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>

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

// In the child after fork: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(const std::vector<char*>& args, const ChildLimits& limits, Pipe out, Pipe err) {
  setpgid(0, 0);
  const rlimit mem{limits.memory_bytes, limits.memory_bytes};
  setrlimit(RLIMIT_AS, &mem);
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

// Waits for the exit until the deadline; false if it is still running.
bool wait_until(pid_t pid, Clock::time_point deadline, int& status) {
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return true;
    if (Clock::now() >= deadline) return false;
    usleep(2000);
  }
}

}  // namespace

ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits) {
  const Pipe out = make_pipe();
  const Pipe err = make_pipe();
  std::vector<char*> args;  // built before fork: the child only calls async-signal-safe functions
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw Error(ExitCode::no_context, std::string("grade: cannot fork: ") + std::strerror(errno));
  if (pid == 0) exec_child(args, limits, out, err);
  setpgid(pid, pid);  // also here, so that a kill before the child's own call still reaches its group
  close(out.write);
  close(err.write);
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.timeout_s));
  ChildOutcome outcome;
  int status = 0;
  const bool finished = read_until(deadline, out.read, err.read, outcome) && wait_until(pid, deadline, status);
  if (!finished) {
    kill(-pid, SIGKILL);
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    outcome.timed_out = true;
  } else if (WIFSIGNALED(status)) {
    outcome.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    outcome.exit_code = WEXITSTATUS(status);
  }
  close(out.read);
  close(err.read);
  outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

std::string signal_name(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

}  // namespace sheen

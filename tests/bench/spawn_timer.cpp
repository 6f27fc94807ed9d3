// spawn_timer RUNS CMD... [--- CMD...]... : the median wall time and CPU
// time (user + system, from wait4) of each command, a whole process from
// posix_spawn to its exit, with the commands run in turn (a, b, a, b, ...)
// so that each sees the same machine load. On a loaded machine the wall
// times stretch with the load and the CPU times much less. Output: one line
// per command, "wall_median_ms wall_min_ms cpu_median_ms  command". The
// commands' output goes to /dev/null; their exit status is ignored (sheen
// diff exits 2 on a failing pair). A clock in the parent, not `date` in a
// shell, so that no exec of a helper is counted.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace {

using Command = std::vector<char*>;  // null-terminated argv

std::vector<Command> split_commands(int argc, char** argv) {
  std::vector<Command> commands(1);
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "---") {
      commands.emplace_back();
      continue;
    }
    commands.back().push_back(argv[i]);
  }
  for (Command& c : commands) c.push_back(nullptr);
  return commands;
}

struct Times {
  double wall_ms = -1.0, cpu_ms = 0.0;  // wall -1: the command did not start
};

double ms(const timeval& t) { return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3; }

// Spawn to reaped exit, and the child's user + system time.
Times time_one(const Command& command) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, command[0], &actions, nullptr, command.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return {};
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const auto end = std::chrono::steady_clock::now();
  return {std::chrono::duration<double, std::milli>(end - start).count(), ms(usage.ru_utime) + ms(usage.ru_stime)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

std::string joined(const Command& command) {
  std::string s;
  for (char* const* a = command.data(); *a != nullptr; ++a) s += (s.empty() ? "" : " ") + std::string(*a);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 2 ? std::atoi(argv[1]) : 0;
  if (runs < 1) {
    std::fprintf(stderr, "usage: spawn_timer RUNS CMD... [--- CMD...]...\n");
    return 2;
  }
  const std::vector<Command> commands = split_commands(argc, argv);
  std::vector<std::vector<double>> wall(commands.size()), cpu(commands.size());
  for (const Command& c : commands) time_one(c);  // warm the page cache
  for (int r = 0; r < runs; ++r) {
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const Times t = time_one(commands[i]);
      if (t.wall_ms < 0) {
        std::fprintf(stderr, "spawn_timer: cannot start %s\n", commands[i][0]);
        return 1;
      }
      wall[i].push_back(t.wall_ms);
      cpu[i].push_back(t.cpu_ms);
    }
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    std::printf("%8.2f %8.2f %8.2f  %s\n", median(wall[i]), *std::min_element(wall[i].begin(), wall[i].end()),
                median(cpu[i]), joined(commands[i]).c_str());
  }
  return 0;
}

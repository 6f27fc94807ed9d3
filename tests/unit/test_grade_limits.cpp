// `sheen grade`'s limits and its own failures: --timeout and --memory, the
// CPU-time limit against the wall clock, interrupts killing the children,
// and the grader's output failures leaving no score behind
// (docs/grading.md, "Isolation and limits"; docs/reliability.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <functional>
#include <sstream>
#include <thread>

#include "golden_test_util.h"
#include "grade_test_util.h"
#include "grade/child_process.h"
#include "grade/grade_limits.h"
#include "grade/grade_run.h"
#include "grade/interrupt.h"
#include "grade/score_files.h"
#include "util/error.h"

namespace sheen {
namespace {
using grade_test::tmp_dir;
namespace fs = std::filesystem;

ExitCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return ExitCode::ok;
}

TEST(GradeLimits, TimeoutMustBeFinitePositiveAndBounded) {
  EXPECT_EQ(parse_timeout("20"), 20.0);
  EXPECT_EQ(parse_timeout("0.5"), 0.5);
  EXPECT_EQ(parse_timeout("3600"), kMaxTimeoutSeconds);
  for (const char* bad : {"nan", "inf", "1e10", "-1", "0", "3600.5", "", "abc", "5s"})
    EXPECT_EQ(code_of([&] { parse_timeout(bad); }), ExitCode::usage) << bad;
}

TEST(GradeLimits, MemoryTakesBytesOrPowersOf1024) {
  EXPECT_EQ(parse_memory("8G"), 8ull << 30);
  EXPECT_EQ(parse_memory("1536M"), 1536ull << 20);
  EXPECT_EQ(parse_memory("4096"), 4096u);
  for (const char* bad : {"0", "1.5G", "-1", "8T", "", "G", "99999999999999999999"})
    EXPECT_EQ(code_of([&] { parse_memory(bad); }), ExitCode::usage) << bad;
}

TEST(GradeLimits, TheBudgetIsSharedByTheJobsWithACeilingAndAFloor) {
  EXPECT_EQ(task_memory_limit(12ull << 30, 1), kMaxTaskMemory);
  EXPECT_EQ(task_memory_limit(12ull << 30, 8), 1536ull << 20);
  EXPECT_EQ(code_of([] { task_memory_limit(12ull << 30, 64); }), ExitCode::usage);
  EXPECT_EQ(code_of([] { task_memory_limit(task_memory_floor() - 1, 1); }), ExitCode::usage);
  EXPECT_EQ(task_memory_limit(2 * task_memory_floor(), 2), task_memory_floor());
  EXPECT_GE(task_memory_floor(), 544ull << 20);
  EXPECT_GE(default_memory_budget(), task_memory_floor());  // one task alone always fits
  const std::uint64_t physical =
      static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  EXPECT_LE(default_memory_budget(), std::max(std::min(physical, cgroup_memory_limit()) / 2, task_memory_floor()));
  const ChildLimits limits = task_limits(3.0, 2ull << 30);
  EXPECT_EQ(limits.cpu_s, 3.0);
  EXPECT_EQ(limits.wall_s, kWallClockFactor * 3.0);
}

ChildOutcome sh(const std::string& script, double cpu_s, double wall_s) {
  ChildLimits limits;
  limits.cpu_s = cpu_s;
  limits.wall_s = wall_s;
  return run_child({"/bin/sh", "-c", script}, limits);
}

TEST(GradeChild, TheCpuLimitEndsABusyChild) {
  const ChildOutcome o = sh("while :; do :; done", 1.0, 120.0);
  EXPECT_TRUE(o.cpu_exceeded);
  EXPECT_FALSE(o.wall_exceeded);
  EXPECT_EQ(o.signal, 0);
  // The kernel enforces RLIMIT_CPU on its scheduler clock, while rusage's
  // user + system time is sampled per tick: on a loaded machine it read
  // 0.88 s for a child stopped at 1 s. The limit, not an early kill, ended it.
  EXPECT_GE(o.cpu_seconds, 0.5);
}

TEST(GradeChild, WaitingCostsNoCpuTime) {
  // 1.5 s of wall clock against a 1 s CPU limit: not a timeout.
  const ChildOutcome o = sh("sleep 1.5; echo done", 1.0, 60.0);
  EXPECT_FALSE(o.cpu_exceeded || o.wall_exceeded);
  EXPECT_EQ(o.out, "done\n");
  EXPECT_GE(o.seconds, 1.5);
}

TEST(GradeChild, KillingTheRunningChildrenEndsThemAtOnce) {
  std::atomic<bool> ended{false};
  std::thread killer([&] {
    while (!ended) {  // until the child is registered and killed
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      kill_running_children();
    }
  });
  const ChildOutcome o = sh("sleep 30", 60.0, 60.0);
  ended = true;
  killer.join();
  EXPECT_EQ(o.signal, SIGKILL);
  EXPECT_LT(o.seconds, 20.0);
}

TEST(GradeFailure, ScoreFilesAreRemovedUnlessKept) {
  const fs::path dir = tmp_dir("score_files");
  {
    ScoreFiles files;
    files.write(dir / "a.json", "{}\n");
    EXPECT_TRUE(fs::exists(dir / "a.json"));
    EXPECT_EQ(code_of([&] { files.write(dir / "missing/b.json", "{}\n"); }), ExitCode::output);
  }
  EXPECT_FALSE(fs::exists(dir / "a.json"));
  {
    ScoreFiles files;
    files.write(dir / "c.json", "{}\n");
    files.keep();
  }
  EXPECT_TRUE(fs::exists(dir / "c.json"));
}

// `sheen grade` of the reference with a fake task child running `script`:
// the error it must end with (code and a part of the message), and no file
// claiming a score.
void expect_grader_failure(const std::string& name, const std::string& script, ExitCode code,
                           const std::string& message) {
  const fs::path dir = tmp_dir(name);
  GradeOptions o = grade_test::fake_child_options(dir, script);
  o.json_file = (dir / "result.json").string();
  o.gradescope_file = (dir / "results.json").string();
  std::ostringstream out;
  try {
    run_grade(o, out);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code);
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
  for (const char* file : {"out/grade.json", "out/report.html", "result.json", "results.json"})
    EXPECT_FALSE(fs::exists(dir / file)) << file;
}

// Exits only the grader's environment causes end the run, never a score.
TEST(GradeFailure, AChildThatCouldNotSaveFailsTheRunAndWritesNothing) {
  expect_grader_failure("unsaved", "echo 'sheen: OUT/images/x.render.png: cannot write image: No space left' >&2; exit 7",
                        ExitCode::output, "task 0: the grader could not save its results: OUT/images/x.render.png");
}

TEST(GradeFailure, AChildWithoutAContextOrThatCannotStartFailsTheRun) {
  expect_grader_failure("no_context", "echo 'sheen: no OpenGL context: eglInitialize' >&2; exit 4", ExitCode::no_context,
                        "task 0: the task child has no OpenGL context: no OpenGL context: eglInitialize");
  expect_grader_failure("no_exec", "exit 127", ExitCode::no_context, "task 0: could not start the task child");
}

}  // namespace
}  // namespace sheen

#pragma once
// Shared by the tests that grade whole submissions (test_grade*.cpp): run
// `sheen grade` on a folder once and check every task's status and blame.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "golden_test_util.h"
#include "grade/grade_result.h"
#include "grade/grade_run.h"
#include "grade/submission_files.h"
#include "test_paths.h"

namespace sheen::grade_test {
namespace fs = std::filesystem;

inline fs::path tmp_dir(const std::string& name) {
  const fs::path dir = fs::path(SHEEN_TEST_TMP) / "grade" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline fs::path submissions() { return fs::path(SHEEN_SOURCE_DIR) / "tests/submissions"; }

struct Graded {
  int code = -1;
  std::string output;
  nlohmann::json doc;
};

// What identifies a grading's inputs: the binary (size and modification
// time), the arguments and every file of the submission (name and bytes).
inline std::string grading_key(const fs::path& dir, const std::string& args) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  auto mix = [&h](const std::string& bytes) {
    for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // a separator, so "ab"+"c" != "a"+"bc"
  };
  const fs::path binary = SHEEN_BINARY;
  mix(std::to_string(fs::file_size(binary)));
  mix(std::to_string(fs::last_write_time(binary).time_since_epoch().count()));
  mix(dir.string());
  mix(args);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    mix(file.filename().string());
    mix(golden_test::read_file(file));
  }
  return fmt::format("{:016x}", h);
}

// `sheen grade DIR ARGS` (DIR: tests/submissions/NAME unless given). A
// committed submission is graded once per set of inputs, whichever test
// process asks first: ctest runs every test in a process of its own, so the
// result is kept in SHEEN_TEST_TMP/gradings/<key>/ and a second process that
// asks while the first grades waits on the folder's lock (flock) and reads
// it. A folder made by the test itself is graded every time.
inline const Graded& graded(const std::string& name, const std::string& args = "", fs::path dir = {}) {
  static std::map<std::string, Graded> cache;
  const std::string key = name + " " + args;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const bool shared = dir.empty();
  if (shared) dir = submissions() / name;
  const std::string suite = ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  const fs::path work = shared && fs::is_directory(dir)
                            ? fs::path(SHEEN_TEST_TMP) / "gradings" / (name + "-" + grading_key(dir, args))
                            : tmp_dir(suite + "/sub_" + name + (args.empty() ? "" : "_args"));
  fs::create_directories(work);
  const int lock = ::open((work / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);
  if (!fs::exists(work / "exit_code.txt")) {
    fs::remove_all(work / "out");
    fs::remove(work / "result.json");
    // Committed submissions share one variant cache (variant goldens, fault
    // goldens, built-in cube maps: grade/variant_cache.h, safe for concurrent
    // gradings), as a course's batch does; a grade does not depend on it.
    const std::string shared_cache = shared && args.find("--variant-cache") == std::string::npos
                                  ? " --variant-cache " + (fs::path(SHEEN_TEST_TMP) / "variant-cache").string()
                                  : "";
    const std::string line = std::string(SHEEN_BINARY) + " grade " + dir.string() + " --out " +
                             (work / "out").string() + " --json " + (work / "result.json").string() + " " + args +
                             shared_cache + " >" + (work / "log.txt").string() + " 2>&1";
    const int status = std::system(line.c_str());
    std::ofstream(work / "exit_code.txt") << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  Graded g;
  g.code = std::stoi(golden_test::read_file(work / "exit_code.txt"));
  g.output = golden_test::read_file(work / "log.txt");
  if (fs::exists(work / "result.json")) g.doc = nlohmann::json::parse(golden_test::read_file(work / "result.json"));
  if (lock >= 0) ::close(lock);
  return cache[key] = g;
}

// Options that grade the reference solutions into DIR/out with a fake
// `sheen grade-task`: a shell script running `script`, for the tests of how
// the parent reads a child that misbehaves.
inline GradeOptions fake_child_options(const fs::path& dir, const std::string& script) {
  const fs::path fake = dir / "fake.sh";
  golden_test::write_file(fake, "#!/bin/sh\n" + script + "\n");
  fs::permissions(fake, fs::perms::owner_all);
  GradeOptions o;
  o.dir = fs::path(SHEEN_SOURCE_DIR) / "glsl";
  o.out = (dir / "out").string();
  o.self = fake;
  return o;
}

using Statuses = std::array<const char*, kTaskCount>;
using Blames = std::array<const char*, kTaskCount>;  // nullptr: no "blame" field
constexpr const char* P = "pass";

// Every task's status, blame and the total must be exactly these.
inline void expect_grades(const Graded& g, const Statuses& statuses, double total, const Blames& blames = {}) {
  ASSERT_TRUE(g.doc.is_object()) << g.output;
  EXPECT_EQ(g.doc["score"].get<double>(), total) << g.output;
  ASSERT_EQ(g.doc["tasks"].size(), static_cast<std::size_t>(kTaskCount)) << g.output;
  for (int t = 0; t < kTaskCount; ++t) {
    const auto& task = g.doc["tasks"][static_cast<std::size_t>(t)];
    EXPECT_EQ(task["status"], statuses[static_cast<std::size_t>(t)]) << "task " << t << "\n" << g.output;
    const char* blame = blames[static_cast<std::size_t>(t)];
    if (blame) EXPECT_EQ(task.value("/blame/file"_json_pointer, ""), blame) << "task " << t << "\n" << g.output;
    else EXPECT_FALSE(task.contains("blame")) << "task " << t << "\n" << g.output;
  }
  EXPECT_EQ(g.code, total == 100.0 ? 0 : 1) << g.output;
}

inline const nlohmann::json& task_of(const Graded& g, int task) { return g.doc["tasks"][static_cast<std::size_t>(task)]; }

// Task `task`'s blame gradings: A (reference torus.vert) and B (reference
// fragment shader) passed these many of 4 scenes.
inline void expect_blame_counts(const Graded& g, int task, int a_passing, int b_passing) {
  const nlohmann::json& b = task_of(g, task)["blame"];
  EXPECT_EQ(b["with_reference_vert"]["passing"], a_passing) << b;
  EXPECT_EQ(b["with_reference_frag"]["passing"], b_passing) << b;
  EXPECT_EQ(b["with_reference_vert"]["scenes"], 4) << b;
  EXPECT_EQ(b["with_reference_frag"]["scenes"], 4) << b;
}

}  // namespace sheen::grade_test

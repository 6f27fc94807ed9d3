#pragma once
// `sheen grade DIR1 DIR2 ...`: many submissions, their task children run up
// to --jobs at once; `--shard i/n` grades one round-robin slice; `--merge`
// joins shard folders (docs/grading.md, "Many submissions").
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grade/grade_run.h"

namespace sheen {

struct Shard {
  int index = 1;  // 1-based
  int count = 1;
};

// "i/n" with 1 <= i <= n; Error(usage) naming --shard otherwise.
Shard parse_shard(const std::string& text);

struct BatchOptions {
  std::vector<std::filesystem::path> dirs;  // in the order given
  GradeOptions base;                        // limits, roots, strict, gpu, self; base.out = the root
  std::string csv;                          // default OUT/grades.csv
  std::string junit;                        // --junit: one testsuite per submission ("" none)
  int jobs = 1;                             // task children at once
  Shard shard;
  bool progress = false;                    // "graded 3/120 submissions" on stderr
};

// Per-submission folder names: the folder's name; a repeated one gets "-2",
// "-3", ... in the order given (whatever the shard).
std::vector<std::string> submission_names(const std::vector<std::filesystem::path>& dirs);

// Grades the shard's submissions, writes OUT/NAME/grade.json + report.html
// each, OUT/grades.json (the shard's results) and the CSV. Returns 0, or
// 128 + the signal after an interrupt (grade/interrupt.h): then only the
// submissions whose tasks all finished are written, and grades.json lists the
// others. Error(input) for a missing or empty DIR, before anything is graded;
// Error(output) if anything could not be saved, with none of the outputs left.
int run_grade_batch(const BatchOptions& options, std::ostream& out);

// Reads DIR/grades.json of every shard folder and writes the combined
// OUT/grades.json (or json_file) and the CSV in the original order.
// Error(input) if a position is missing or repeated, the shards disagree, or
// one was interrupted.
int run_grade_merge(const std::vector<std::filesystem::path>& shard_dirs, const std::string& out_dir,
                    const std::string& csv, const std::string& json_file, std::ostream& out);

// One row per entry of a grades.json: dir,score,task0..task9,status0..status9,
// variant0..variant9 (the task's matched variant), blame0..blame9 (the blamed
// file of a partial or failing task, "" otherwise).
std::string grades_csv(const nlohmann::json& grades);

}  // namespace sheen

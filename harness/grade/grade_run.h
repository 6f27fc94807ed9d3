#pragma once
// `sheen grade DIR`: every task of one submission, each in its own child
// process (`sheen grade-task`), scored and reported (docs/grading.md).
#include <filesystem>
#include <ostream>
#include <string>

#include "golden/golden_paths.h"
#include "grade/child_process.h"

namespace sheen {

struct GradeOptions {
  std::filesystem::path dir;  // the student's glsl/ folder
  std::string out;            // default out/grade/<dir name>
  std::string json_file;      // --json: the result also here ("" none)
  bool strict = false;        // no leniency
  ChildLimits limits;
  GoldenRoots roots;
  std::string gpu = "surfaceless";
  std::filesystem::path self = "/proc/self/exe";  // the sheen binary the children run
};

// Prints the table and writes OUT/grade.json (and --json). Returns 0 if every
// task passes, 1 otherwise. Error(input) for a missing or empty DIR.
int run_grade(const GradeOptions& options, std::ostream& out);

}  // namespace sheen

#pragma once
// What `sheen grade` prints and writes for one submission (docs/grading.md,
// "Output").
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grade/grade_result.h"

namespace sheen {

struct GradeReport {
  std::string submission;  // the submission folder's name
  std::vector<TaskGrade> tasks;
  bool strict = false;
  double timeout_s = 0.0;       // CPU seconds per task child
  double wall_timeout_s = 0.0;  // the wall-clock safety net
  std::uint64_t memory_bytes = 0;
};

double total_score(const GradeReport& report);  // sum of the task scores, 0..100

// {"submission", "score", "tasks": [task_json...], "driver", "strict", "limits"}.
nlohmann::json grade_json(const GradeReport& report);

std::string grade_table_header();
// "   2  partial          7.5   3/4   none          reference"
std::string grade_table_row(const TaskGrade& task);
// The reason of a task that did not pass, "" for a pass.
std::string grade_detail(const TaskGrade& task);
// "blame torus.vert (with the reference torus.vert 4/4 scenes pass, ...)"; "" without blame.
std::string blame_text(const TaskGrade& task);

// Pretty JSON (invalid UTF-8 replaced) + newline: the text of every JSON file
// sheen grade writes.
std::string grade_json_text(const nlohmann::json& doc);

}  // namespace sheen

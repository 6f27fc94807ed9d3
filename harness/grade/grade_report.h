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
  std::string score_rule;  // grade/task_score.h's score_rule_text of the rubric used
  std::vector<TaskGrade> tasks;
  bool strict = false;
  double timeout_s = 0.0;       // CPU seconds per task child
  double wall_timeout_s = 0.0;  // the wall-clock safety net
  std::uint64_t memory_bytes = 0;
};

double total_score(const GradeReport& report);  // sum of the task scores, 0..100

// A fault named once for the submission, with the tasks it costs points
// (today: torus.vert, found by blame; docs/grading.md, "One fault").
struct SubmissionFault {
  std::string file;        // "torus.vert"
  std::string severity;    // the worst over its tasks
  std::vector<int> tasks;  // the tasks it costs points
  double points = 0.0;     // all it costs, summed over those tasks
  std::string name;        // the named fault its scenes matched (grade/fault_space.h), "" if none
};
std::vector<SubmissionFault> submission_faults(const GradeReport& report);
// "minor fault in torus.vert: tasks 4, 5 (2 off each), 4 points in all; with
// the reference torus.vert their fragment shaders pass"
std::string fault_text(const SubmissionFault& fault, const GradeReport& report);

// {"submission", "score", "score_rule", "faults", "tasks": [task_json...],
// "driver", "strict", "limits"}.
nlohmann::json grade_json(const GradeReport& report);

std::string grade_table_header();
// "   2  partial          7.5   3/4   none          reference"
std::string grade_table_row(const TaskGrade& task);
// The reason of a task that did not pass, with its blame and deduction; ""
// for a pass.
std::string grade_detail(const TaskGrade& task);
// "blame torus.vert (with the reference torus.vert 4/4 scenes pass, ...)"; "" without blame.
std::string blame_text(const TaskGrade& task);
// "deduction 2 (minor): ..."; "" without one.
std::string deduction_text(const TaskGrade& task);

// Pretty JSON (invalid UTF-8 replaced) + newline: the text of every JSON file
// sheen grade writes.
std::string grade_json_text(const nlohmann::json& doc);

}  // namespace sheen

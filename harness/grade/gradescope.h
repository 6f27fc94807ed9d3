#pragma once
// Gradescope's autograder results.json for one graded submission
// (docs/grading.md, "Gradescope").
#include <string>

#include <nlohmann/json.hpp>

#include "grade/grade_report.h"

namespace sheen {

// {"score": total, "tests": [{"name": "Task N: NN_x.frag", "score", "max_score": 10,
// "output": gradescope_output(task)}, ...]}.
nlohmann::json gradescope_json(const GradeReport& report);

// The text a student reads under a test: status, leniency, reason, every
// failing scene with its metrics, and the compile log if there is one.
std::string gradescope_output(const TaskGrade& task);

}  // namespace sheen

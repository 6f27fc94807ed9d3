#pragma once
// Gradescope's autograder results.json for one graded submission
// (docs/grading.md, "Gradescope").
#include <string>

#include <nlohmann/json.hpp>

#include "grade/grade_report.h"

namespace sheen {

// Gradescope's formats for a test's output are "text", "html", "md",
// "simple_format" and "ansi"; "text" shows it as it is, nothing interpreted.
inline constexpr const char* kGradescopeOutputFormat = "text";

// {"score": total, "tests": [{"name": "Task N: NN_x.frag", "score", "max_score": 10,
// "output": gradescope_output(task), "output_format": "text"}, ...]}.
nlohmann::json gradescope_json(const GradeReport& report);

// The text a student reads under a test: status, leniency, reason, every
// failing scene with its metrics, and the compile log if there is one;
// plain_text (no control characters: the log quotes the student's file).
std::string gradescope_output(const TaskGrade& task);

// A failing scene's one line: "max_error 0.2510, 812 pixels failing, 0
// non-finite; 25% of the torus off, ...; REASON" (also JUnit's failure message).
std::string scene_failure_text(const SceneGrade& scene);

}  // namespace sheen

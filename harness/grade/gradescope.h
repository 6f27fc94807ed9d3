#pragma once
// Gradescope's autograder results.json for one graded submission
// (docs/grading.md, "Gradescope").
#include <string>

#include <nlohmann/json.hpp>

#include "grade/grade_html.h"
#include "grade/grade_report.h"

namespace sheen {

// Gradescope's formats for a test's output are "text", "html", "md",
// "simple_format" and "ansi"; "text" shows it as it is, nothing interpreted.
inline constexpr const char* kGradescopeOutputFormat = "text";

// {"score": total, "output", "visibility": "visible", "tests": [{"name": "Task N:
// NN_x.frag", "score", "max_score": 10, "output": gradescope_output(task),
// "output_format": "text", "visibility": "visible"}, ...]}.
nlohmann::json gradescope_json(const GradeReport& report);

// The same, and the top-level output as HTML ("output_format": "html"): its
// text in <pre>, then for each task that did not pass the pictures of its
// first failing scene that the child saved (sources.images), as the HTML
// report shows them (`sheen grade --gradescope-pictures`).
nlohmann::json gradescope_json(const GradeReport& report, const HtmlSources& pictures);

// The text a student reads under a test: status, leniency, reason, every
// failing scene with its metrics, and the compile log if there is one;
// plain_text (no control characters: the log quotes the student's file).
std::string gradescope_output(const TaskGrade& task);

// A failing scene's one line: "max_error 0.2510, 812 pixels failing, 0
// non-finite; 25% of the torus off, ...; REASON" (also JUnit's failure message).
std::string scene_failure_text(const SceneGrade& scene);

}  // namespace sheen

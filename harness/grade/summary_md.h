#pragma once
// `sheen grade --summary-md FILE`: the grade as GitHub-flavoured Markdown,
// for a GitHub Actions job summary ($GITHUB_STEP_SUMMARY) or a pull request
// comment (docs/deploy.md, "GitHub Classroom").
#include <string>
#include <string_view>

#include "grade/grade_report.h"

namespace sheen {

// A heading with the submission and total, the score rule, each fault named
// once, and a table: task, file, status, score, why (the task's reason,
// blame and deduction as the terminal prints them).
std::string summary_markdown(const GradeReport& report);

// Student text (a reason quoting a compile log, a folder name) as one
// table cell: control characters removed, line breaks as spaces, HTML
// escaped (GitHub renders HTML in Markdown), and the characters Markdown
// or a table reads as syntax (\ ` * _ [ ] | ~) backslash-escaped.
std::string markdown_cell(std::string_view text);

}  // namespace sheen

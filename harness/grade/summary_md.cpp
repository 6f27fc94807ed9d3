#include "grade/summary_md.h"

#include <fmt/format.h>

#include "grade/grade_html.h"
#include "util/plain_text.h"
#include "grade/submission_files.h"

namespace sheen {

std::string markdown_cell(std::string_view text) {
  std::string cell;
  for (const char c : html_escape(plain_text(text))) {
    if (c == '\n' || c == '\t') {
      cell += ' ';
      continue;
    }
    if (std::string_view("\\`*_[]|~").find(c) != std::string_view::npos) cell += '\\';
    cell += c;
  }
  return cell;
}

std::string summary_markdown(const GradeReport& report) {
  std::string md = fmt::format("## sheen grade: {}: {:.1f} / 100\n\n", markdown_cell(report.submission),
                               total_score(report));
  md += "| task | file | status | score | why |\n|---:|---|---|---:|---|\n";
  for (const auto& t : report.tasks)
    md += fmt::format("| {} | {} | {} | {:.1f} | {} |\n", t.task, fragment_file_names()[static_cast<std::size_t>(t.task)],
                      task_status_name(t.status), t.score, markdown_cell(grade_detail(t)));
  const auto faults = submission_faults(report);
  if (!faults.empty()) md += "\n";
  for (const auto& f : faults) md += "- " + markdown_cell(fault_text(f, report)) + "\n";
  return md + "\n" + markdown_cell("score rule: " + report.score_rule) + "\n";
}

}  // namespace sheen

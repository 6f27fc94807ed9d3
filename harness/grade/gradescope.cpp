#include "grade/gradescope.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/plain_text.h"
#include "grade/submission_files.h"
#include "grade/task_score.h"

namespace sheen {

std::string scene_failure_text(const SceneGrade& s) {
  std::string text =
      fmt::format("max_error {:.4f}, {} pixels failing, {} non-finite", s.max_error, s.failing, s.nonfinite);
  if (s.deviation) text += "; " + deviation_text(*s.deviation);
  return s.reason.empty() ? text : text + "; " + s.reason;
}

std::string gradescope_output(const TaskGrade& t) {
  std::string text =
      fmt::format("status: {}\nleniency: {}\nvariant: {}\n", task_status_name(t.status), t.leniency, t.variant);
  if (!t.reason.empty()) text += "reason: " + t.reason + "\n";
  if (t.blame) text += blame_text(t) + "\n";
  if (t.deduction) text += deduction_text(t) + "\n";
  for (const auto& s : t.scenes)
    if (!scene_passes(s)) text += "failing scene " + s.scene + ": " + scene_failure_text(s) + "\n";
  if (!t.log.empty()) text += "compile log:\n" + t.log + (t.log.ends_with('\n') ? "" : "\n");
  return plain_text(text);
}

nlohmann::json gradescope_json(const GradeReport& report) {
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : report.tasks) {
    const std::string& file = fragment_file_names()[static_cast<std::size_t>(t.task)];
    tests.push_back({{"name", fmt::format("Task {}: {}", t.task, file)},
                     {"score", t.score},
                     {"max_score", 10.0},
                     {"output", gradescope_output(t)},
                     {"output_format", kGradescopeOutputFormat},
                     {"visibility", "visible"}});
  }
  // Gradescope shows the top-level output above the tests: the rule, and
  // each fault named once for the submission.
  std::string output = "score rule: " + report.score_rule + "\n";
  for (const auto& f : submission_faults(report)) output += fault_text(f, report) + "\n";
  return {{"score", total_score(report)}, {"output", output}, {"visibility", "visible"}, {"tests", tests}};
}

nlohmann::json gradescope_json(const GradeReport& report, const HtmlSources& pictures) {
  nlohmann::json doc = gradescope_json(report);
  std::string html = "<pre>" + html_escape(plain_text(doc["output"].get<std::string>())) + "</pre>\n";
  for (const auto& t : report.tasks) {
    const auto failing = std::find_if(t.scenes.begin(), t.scenes.end(), [](const auto& s) { return !scene_passes(s); });
    if (t.status == TaskStatus::pass || failing == t.scenes.end()) continue;
    const std::string figures = scene_pictures_html(pictures, t.task, failing->scene);
    if (!figures.empty()) html += fmt::format("<h3>Task {}: {}</h3>\n{}", t.task, html_escape(failing->scene), figures);
  }
  doc["output"] = html;
  doc["output_format"] = "html";
  return doc;
}

}  // namespace sheen

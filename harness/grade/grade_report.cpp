#include "grade/grade_report.h"

#include <fstream>

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {

double total_score(const GradeReport& report) {
  double total = 0.0;
  for (const auto& t : report.tasks) total += t.score;
  return total;
}

nlohmann::json grade_json(const GradeReport& report) {
  nlohmann::json tasks = nlohmann::json::array();
  nlohmann::json driver;  // the first child that reported one
  for (const auto& t : report.tasks) {
    nlohmann::json j = task_json(t);
    j.erase("driver");
    tasks.push_back(j);
    if (driver.is_null()) driver = t.driver;
  }
  return {{"submission", report.submission},
          {"score", total_score(report)},
          {"tasks", tasks},
          {"driver", driver},
          {"strict", report.strict},
          {"limits",
           {{"timeout_s", report.timeout_s},
            {"wall_timeout_s", report.wall_timeout_s},
            {"memory_bytes", report.memory_bytes}}}};
}

std::string grade_table_header() { return "task  status         score  scenes  leniency      variant"; }

std::string grade_table_row(const TaskGrade& t) {
  return fmt::format("{:>4}  {:<13} {:>6.1f}  {:>2}/{:<3}  {:<12}  {}", t.task, task_status_name(t.status), t.score,
                     scenes_passing(t), t.scenes.size(), t.leniency, t.variant);
}

std::string blame_text(const TaskGrade& t) {
  if (!t.blame) return "";
  const TaskBlame& b = *t.blame;
  return fmt::format("blame {} (with the reference torus.vert {}/{} scenes pass, with the reference fragment shader {}/{})",
                     b.file, b.with_reference_vert.passing, b.with_reference_vert.scenes,
                     b.with_reference_frag.passing, b.with_reference_frag.scenes);
}

std::string grade_detail(const TaskGrade& t) {
  if (t.status == TaskStatus::pass) return "";
  return t.blame ? t.reason + "; " + blame_text(t) : t.reason;
}

std::string grade_json_text(const nlohmann::json& doc) { return json_text(doc, 2) + "\n"; }


}  // namespace sheen

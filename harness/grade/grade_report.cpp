#include "grade/grade_report.h"

#include <fstream>

#include <fmt/format.h>

#include "grade/fault_space.h"
#include "grade/submission_files.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {

double total_score(const GradeReport& report) {
  double total = 0.0;
  for (const auto& t : report.tasks) total += t.score;
  return total;
}

std::vector<SubmissionFault> submission_faults(const GradeReport& report) {
  SubmissionFault vert{kVertexFileName, "", {}, 0.0, ""};
  for (const auto& t : report.tasks) {
    if (!t.deduction || t.deduction->fault != kVertexFileName) continue;
    vert.tasks.push_back(t.task);
    vert.points += t.deduction->points;
    if (vert.severity != "major") vert.severity = t.deduction->severity;
    for (const auto& scene : t.scenes)
      if (const FaultModel* f = fault_model(scene.fault); f && f->in_torus_vert && vert.name.empty())
        vert.name = scene.fault;
  }
  if (vert.tasks.empty()) return {};
  return {vert};
}

std::string fault_text(const SubmissionFault& f, const GradeReport& report) {
  std::string tasks;
  for (const int task : f.tasks) {
    const TaskGrade& t = report.tasks[static_cast<std::size_t>(task)];
    tasks += fmt::format("{}{} ({} off)", tasks.empty() ? "" : ", ", task, t.deduction->points);
  }
  const FaultModel* named = f.name.empty() ? nullptr : fault_model(f.name);
  return fmt::format("{} fault in {}{}: tasks {}, {} points in all; with the reference {} their fragment shaders pass",
                     f.severity, f.file, named ? fmt::format(" ({})", named->name) : "", tasks, f.points, f.file);
}

nlohmann::json faults_json(const GradeReport& report) {
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : submission_faults(report))
    faults.push_back({{"file", f.file}, {"severity", f.severity}, {"tasks", f.tasks}, {"points", f.points},
                      {"name", f.name}, {"reason", fault_text(f, report)}});
  return faults;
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
          {"score_rule", report.score_rule},
          {"faults", faults_json(report)},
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

std::string deduction_text(const TaskGrade& t) {
  if (!t.deduction) return "";
  return fmt::format("deduction {} ({}): {}", t.deduction->points, t.deduction->severity, t.deduction->reason);
}

std::string grade_detail(const TaskGrade& t) {
  if (t.status == TaskStatus::pass) return "";
  std::string text = t.reason;
  for (const std::string& part : {blame_text(t), deduction_text(t)})
    if (!part.empty()) text += "; " + part;
  return text;
}

std::string grade_json_text(const nlohmann::json& doc) { return json_text(doc, 2) + "\n"; }


}  // namespace sheen

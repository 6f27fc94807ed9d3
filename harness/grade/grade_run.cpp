#include "grade/grade_run.h"

#include <fmt/format.h>

#include "golden/output_dir.h"
#include "grade/grade_html.h"
#include "grade/grade_task.h"
#include "grade/gradescope.h"
#include "grade/submission_files.h"
#include "grade/task_score.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

// `sheen grade-task` of vert + frag; save_dir "" keeps no pictures.
std::vector<std::string> child_argv(const GradeOptions& o, int task, const fs::path& vert, const fs::path& frag,
                                    const std::vector<fs::path>& scenes, const fs::path& save_dir) {
  std::vector<std::string> argv{o.self.string(), "grade-task", "--task", std::to_string(task),
                                "--vert", vert.string(), "--frag", frag.string(),
                                "--golden", o.roots.golden.string(), "--scenes-root", o.roots.scenes.string(),
                                "--gpu", o.gpu, "--variant-cache", variant_cache_folder(o).string()};
  if (!save_dir.empty()) argv.insert(argv.end(), {"--save", save_dir.string()});
  if (o.strict) argv.push_back("--strict");
  for (const auto& s : scenes) argv.push_back(s.string());
  return argv;
}

// What the child left: its JSON result, or why there is none.
TaskGrade task_from_outcome(int task, const ChildOutcome& o, double timeout_s) {
  if (o.timed_out)
    return failed_task(task, TaskStatus::timeout, fmt::format("no result within {} s: killed", timeout_s));
  if (o.signal != 0) {
    TaskGrade g = failed_task(task, TaskStatus::crash, "killed by " + signal_name(o.signal));
    g.log = o.err;
    return g;
  }
  try {
    TaskGrade g = task_from_json(nlohmann::json::parse(last_line(o.out)));
    if (g.task == task) return g;
  } catch (const std::exception&) {
  }
  TaskGrade g = failed_task(task, TaskStatus::crash,
                            fmt::format("no result (exit code {}): {}", o.exit_code, last_line(o.err)));
  g.log = o.err;
  return g;
}

void fill_unrun_scenes(TaskGrade& grade, const std::vector<fs::path>& scenes) {
  if (!grade.scenes.empty()) return;
  for (const auto& file : scenes) {
    SceneGrade s;
    s.scene = file.stem().string();
    s.reason = std::string("not judged: ") + task_status_name(grade.status);
    grade.scenes.push_back(s);
  }
}

// One task graded in a child process, isolated and limited like any other.
TaskGrade grade_in_child(const GradeOptions& o, int task, const fs::path& vert, const fs::path& frag,
                         const std::vector<fs::path>& scenes, const fs::path& save_dir) {
  return task_from_outcome(task, run_child(child_argv(o, task, vert, frag, scenes, save_dir), o.limits),
                           o.limits.timeout_s);
}

BlameRun blame_run(const TaskGrade& g) {
  return {task_status_name(g.status), scenes_passing(g), g.scenes.size()};
}

// A and B of docs/grading.md, "Blame"; their pictures are not kept.
TaskBlame blame_task(const GradeOptions& o, int task, const FileCheck& vert, const FileCheck& frag,
                     const std::string& frag_name, const std::vector<fs::path>& scenes) {
  const TaskGrade a = grade_in_child(o, task, o.reference / kVertexFileName, frag.path, scenes, {});
  const TaskGrade b = grade_in_child(o, task, vert.path, o.reference / frag_name, scenes, {});
  return {blame_file(a.status == TaskStatus::pass, b.status == TaskStatus::pass, frag_name), blame_run(a),
          blame_run(b)};
}

}  // namespace

std::string blame_file(bool a_passes, bool b_passes, const std::string& frag_name) {
  if (a_passes && b_passes) return "both files together";
  if (a_passes) return kVertexFileName;
  if (b_passes) return frag_name;
  return "both";
}

TaskGrade grade_submission_task(const GradeOptions& o, int task) {
  const std::vector<fs::path> scenes = grading_scenes(o.roots, task);
  const std::string frag_name = fragment_file_names()[static_cast<std::size_t>(task)];
  const FileCheck vert = check_submission_file(o.dir, kVertexFileName);
  const FileCheck frag = check_submission_file(o.dir, frag_name);
  TaskGrade grade;
  if (!vert.ok || !frag.ok) {
    const FileCheck& bad = vert.ok ? frag : vert;
    grade = failed_task(task, bad.status, bad.reason);
    grade.file = vert.ok ? frag_name : kVertexFileName;
  } else {
    grade = grade_in_child(o, task, vert.path, frag.path, scenes, grade_images_folder(o));
    if (grade.status == TaskStatus::partial || grade.status == TaskStatus::fail)
      grade.blame = blame_task(o, task, vert, frag, frag_name, scenes);
  }
  fill_unrun_scenes(grade, scenes);
  score_task(grade, o.rubric);
  return grade;
}

fs::path grade_output_folder(const GradeOptions& o) {
  if (!o.out.empty()) return o.out;
  return fs::path("out/grade") / fs::canonical(o.dir).filename();
}

fs::path grade_images_folder(const GradeOptions& o) { return grade_output_folder(o) / "images"; }

fs::path variant_cache_folder(const GradeOptions& o) {
  return o.variant_cache.empty() ? grade_output_folder(o) / "variant-cache" : o.variant_cache;
}

GradeReport new_grade_report(const GradeOptions& o) {
  GradeReport report;
  report.submission = fs::canonical(o.dir).filename().string();
  report.score_rule = score_rule_text(o.rubric);
  report.strict = o.strict;
  report.timeout_s = o.limits.timeout_s;
  report.memory_bytes = o.limits.memory_bytes;
  return report;
}

void clear_grade_images(const GradeOptions& o) {
  std::error_code ec;
  fs::remove_all(grade_images_folder(o), ec);
}

void write_grade_outputs(const GradeOptions& o, const GradeReport& report) {
  const nlohmann::json doc = grade_json(report);
  const fs::path folder = grade_output_folder(o);
  make_output_dir(folder);
  write_grade_json(folder / "grade.json", doc);
  if (!o.json_file.empty()) write_grade_json(o.json_file, doc);
  if (!o.gradescope_file.empty()) write_grade_json(o.gradescope_file, gradescope_json(report));
  const fs::path html = o.html_file.empty() ? folder / "report.html" : fs::path(o.html_file);
  write_grade_html(html, report, {grade_images_folder(o), o.roots});
}

int run_grade(const GradeOptions& o, std::ostream& out) {
  require_submission_dir(o.dir);
  GradeReport report = new_grade_report(o);
  clear_grade_images(o);
  out << "grading " << o.dir.string() << (o.strict ? " (strict)" : "") << "\n" << grade_table_header() << "\n";
  for (int task = 0; task < kTaskCount; ++task) {
    report.tasks.push_back(grade_submission_task(o, task));
    out << grade_table_row(report.tasks.back()) << "\n" << std::flush;
  }
  for (const auto& t : report.tasks)
    if (t.status != TaskStatus::pass) out << fmt::format("  task {}: {}\n", t.task, grade_detail(t));
  for (const auto& f : submission_faults(report)) out << "  " << fault_text(f, report) << "\n";
  out << "score rule: " << report.score_rule << "\n";
  write_grade_outputs(o, report);
  out << fmt::format("score {:.1f} / 100; results in {}\n", total_score(report),
                     (grade_output_folder(o) / "grade.json").string());
  return total_score(report) == 100.0 ? 0 : 1;
}

}  // namespace sheen

#include "grade/grade_run.h"

#include <csignal>
#include <optional>

#include <fmt/format.h>

#include "util/output_dir.h"
#include "grade/grade_html.h"
#include "grade/grade_task.h"
#include "grade/gradescope.h"
#include "grade/interrupt.h"
#include "grade/output_lock.h"
#include "grade/submission_files.h"
#include "grade/grade_junit.h"
#include "grade/summary_md.h"
#include "util/error.h"
#include "grade/task_blame.h"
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

// What a task child does besides grading vert + frag.
struct ChildWork {
  fs::path save_dir;  // "" keeps no pictures
  bool blame = false;  // blames the task in the child (reference files of o.reference)
};

// `sheen grade-task` of vert + frag.
std::vector<std::string> child_argv(const GradeOptions& o, int task, const fs::path& vert, const fs::path& frag,
                                    const std::vector<fs::path>& scenes, const ChildWork& work) {
  std::vector<std::string> argv{o.self.string(), "grade-task", "--task", std::to_string(task),
                                "--vert", vert.string(), "--frag", frag.string(),
                                "--golden", o.roots.golden.string(), "--scenes-root", o.roots.scenes.string(),
                                "--gpu", o.gpu, "--variant-cache", variant_cache_folder(o).string()};
  if (!work.save_dir.empty()) argv.insert(argv.end(), {"--save", work.save_dir.string()});
  if (work.blame)
    argv.insert(argv.end(), {"--reference-vert", (o.reference / kVertexFileName).string(), "--reference-frag",
                             (o.reference / fragment_file_names()[static_cast<std::size_t>(task)]).string()});
  if (o.strict) argv.push_back("--strict");
  for (const auto& s : scenes) argv.push_back(s.string());
  return argv;
}

// Exits only the grader's environment causes, never a shader: a file the
// child could not write (its pictures, the variant cache: exit 7, or SIGXFSZ
// where a file-size limit is not ignored), no GL context (exit 4: the context
// exists before any student code runs), a child that could not start (exec
// failed: exit 127, nothing on stdout). Fatal, never a score.
void throw_if_grader_failed(const GradeOptions& opt, int task, const ChildOutcome& o) {
  std::string why = o.signal == SIGXFSZ ? "file size limit exceeded (SIGXFSZ)" : last_line(o.err);
  if (why.starts_with("sheen: ")) why.erase(0, 7);
  const std::string where = fmt::format("grade: {}: task {}: ", opt.dir.string(), task);
  if (o.exit_code == static_cast<int>(ExitCode::output) || o.signal == SIGXFSZ)
    throw Error(ExitCode::output, where + "the grader could not save its results: " + why);
  if (o.exit_code == static_cast<int>(ExitCode::no_context))
    throw Error(ExitCode::no_context, where + "the task child has no OpenGL context: " + why);
  if (o.exit_code == 127 && o.out.empty())
    throw Error(ExitCode::no_context, where + "could not start the task child " + opt.self.string());
}

// The task's JSON line the child printed last, if it is one.
std::optional<TaskGrade> printed_grade(int task, const ChildOutcome& o) {
  try {
    TaskGrade g = task_from_json(nlohmann::json::parse(last_line(o.out)));
    if (g.task == task) return g;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// What the child left: its JSON result, or why there is none. A child
// stopped during blame (its CPU limit, a crash) printed its grade before
// blame began: that grade stands, still to be blamed.
TaskGrade task_from_outcome(int task, const ChildOutcome& o, const ChildLimits& limits) {
  const std::optional<TaskGrade> printed = printed_grade(task, o);
  if (printed && needs_blame(*printed) && !printed->blame) return *printed;
  if (o.cpu_exceeded)
    return failed_task(task, TaskStatus::timeout, fmt::format("more than {} s of CPU time: killed", limits.cpu_s));
  if (o.wall_exceeded)
    return failed_task(task, TaskStatus::timeout,
                       fmt::format("no result within {} s of wall-clock time (the safety net): killed", limits.wall_s));
  if (o.signal != 0) {
    TaskGrade g = failed_task(task, TaskStatus::crash, "killed by " + signal_name(o.signal));
    g.log = o.err;
    return g;
  }
  if (printed) return *printed;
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
                         const std::vector<fs::path>& scenes, const ChildWork& work) {
  const ChildOutcome outcome = run_child(child_argv(o, task, vert, frag, scenes, work), o.limits);
  if (outcome.interrupted) throw Interrupted(interrupt_signal());
  throw_if_grader_failed(o, task, outcome);
  return task_from_outcome(task, outcome, o.limits);
}

// A and B of docs/grading.md, "Blame", each in a child of its own (their
// pictures are not kept): for a task child that was stopped during its own
// blame.
TaskBlame blame_in_children(const GradeOptions& o, int task, const FileCheck& vert, const FileCheck& frag,
                            const std::string& frag_name, const std::vector<fs::path>& scenes) {
  const TaskGrade a = grade_in_child(o, task, o.reference / kVertexFileName, frag.path, scenes, {});
  const TaskGrade b = grade_in_child(o, task, vert.path, o.reference / frag_name, scenes, {});
  return task_blame(a, b, frag_name);
}

}  // namespace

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
    grade = grade_in_child(o, task, vert.path, frag.path, scenes, {grade_images_folder(o), true});
    if (needs_blame(grade) && !grade.blame) grade.blame = blame_in_children(o, task, vert, frag, frag_name, scenes);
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
  report.timeout_s = o.limits.cpu_s;
  report.wall_timeout_s = o.limits.wall_s;
  report.memory_bytes = o.limits.memory_bytes;
  return report;
}

void clear_grade_images(const GradeOptions& o) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(grade_images_folder(o), ec))
    if (is_saved_picture_name(entry.path().filename().string())) fs::remove(entry.path(), ec);
}

void write_grade_outputs(const GradeOptions& o, const GradeReport& report, ScoreFiles& files) {
  const nlohmann::json doc = grade_json(report);
  const fs::path folder = grade_output_folder(o);
  make_output_dir(folder);
  files.write(folder / "grade.json", grade_json_text(doc));
  if (!o.json_file.empty()) files.write(o.json_file, grade_json_text(doc));
  const HtmlSources pictures{grade_images_folder(o), o.roots};
  if (!o.gradescope_file.empty())
    files.write(o.gradescope_file, grade_json_text(o.gradescope_pictures ? gradescope_json(report, pictures)
                                                                          : gradescope_json(report)));
  if (!o.summary_md_file.empty()) files.write(o.summary_md_file, summary_markdown(report));
  if (!o.junit_file.empty())
    files.write(o.junit_file,
                junit_xml("sheen grade", {grade_junit_suite(report.submission, report, grade_images_folder(o))}));
  const fs::path html = o.html_file.empty() ? folder / "report.html" : fs::path(o.html_file);
  files.write(html, grade_html(report, pictures));
}

int run_grade(const GradeOptions& o, std::ostream& out) {
  require_submission_dir(o.dir);
  make_output_dir(grade_output_folder(o));  // an unwritable OUT fails now, not after the grading
  const OutputLock lock(grade_output_folder(o));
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
  ScoreFiles files;
  write_grade_outputs(o, report, files);
  files.keep();
  out << fmt::format("score {:.1f} / 100; results in {}\n", total_score(report),
                     (grade_output_folder(o) / "grade.json").string());
  return total_score(report) == 100.0 ? 0 : 1;
}

}  // namespace sheen

#pragma once
// `sheen grade DIR`: every task of one submission, each in its own child
// process (`sheen grade-task`), scored and reported (docs/grading.md).
#include <filesystem>
#include <ostream>
#include <string>

#include "golden/golden_paths.h"
#include "grade/child_process.h"
#include "grade/grade_report.h"
#include "grade/score_files.h"
#include "grade/task_blame.h"
#include "grade/rubric.h"
#include "util/data_dir.h"

namespace sheen {

struct GradeOptions {
  std::filesystem::path dir;   // the student's glsl/ folder
  std::string out;             // default out/grade/<dir name>
  std::string json_file;       // --json: the result also here ("" none)
  std::string gradescope_file;  // --gradescope: Gradescope's results.json ("" none)
  bool gradescope_pictures = false;  // --gradescope-pictures: its top-level output as HTML with pictures
  std::string html_file;       // --html: default OUT/report.html
  std::string junit_file;      // --junit: JUnit XML (report/grade_junit.h; "" none)
  std::string summary_md_file;  // --summary-md: Markdown (report/summary_md.h; "" none)
  bool strict = false;         // no leniency
  ChildLimits limits;
  GoldenRoots roots;
  std::string gpu = "surfaceless";
  // --variant-cache: the variant goldens' folder (grade/variant_cache.h);
  // "" means OUT/variant-cache (many submissions: ROOT/variant-cache, shared).
  std::filesystem::path variant_cache;
  std::filesystem::path self = "/proc/self/exe";  // the sheen binary the children run
  // The reference shaders blame grades against (docs/grading.md, "Blame").
  std::filesystem::path reference = data_path("glsl");
  Rubric rubric;  // --rubric, loaded by the command (default rubric/cs354.json)
};

// OUT: --out, or out/grade/<dir name>.
std::filesystem::path grade_output_folder(const GradeOptions& options);
// OUT/images: the children's pictures for the HTML report.
std::filesystem::path grade_images_folder(const GradeOptions& options);
// --variant-cache, or OUT/variant-cache.
std::filesystem::path variant_cache_folder(const GradeOptions& options);

// An empty report (no tasks yet) for options.dir.
GradeReport new_grade_report(const GradeOptions& options);
// Removes the previous run's pictures (is_saved_picture_name: nothing else,
// so a file sheen did not write survives), so a report never shows stale ones.
void clear_grade_images(const GradeOptions& options);
// Task N: its files checked, then graded in a child process (which saves its
// pictures under grade_images_folder and blames a partial or failing task;
// two more children blame it if that child was stopped during blame), then
// scored under the rubric (grade/task_score.h).
// Safe to call from several threads. Error(output) when the child could not
// save its pictures (the grader's failure, never a score).
TaskGrade grade_submission_task(const GradeOptions& options, int task);

// OUT/grade.json, the HTML report, and --json / --gradescope / --junit when given,
// through `files` (all or none).
void write_grade_outputs(const GradeOptions& options, const GradeReport& report, ScoreFiles& files);

// Prints the table and writes the outputs above, holding OUT's OutputLock.
// Returns 0 if every task passes, 1 otherwise. Error(input) for a missing or
// empty DIR; Error(output) if anything could not be saved, with none of the
// outputs left.
int run_grade(const GradeOptions& options, std::ostream& out);

}  // namespace sheen

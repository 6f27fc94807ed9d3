// sheen grade DIR: grade a student's glsl/ folder, each task in a child
// process; sheen grade-task (hidden): the child's work, one JSON result on
// stdout. docs/grading.md.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "grade/grade_run.h"
#include "grade/grade_task.h"

namespace sheen::cli {
namespace {

void add_grade_task_command(CLI::App& app, int& exit_code) {
  auto in = std::make_shared<TaskInput>();
  CLI::App* cmd = app.add_subcommand("grade-task", "Internal: one task of sheen grade, a JSON result on stdout");
  cmd->group("");  // hidden from --help
  cmd->add_option("--task", in->task, "Task number")->required()->check(CLI::Range(0, 9));
  cmd->add_option("--vert", in->vertex_file, "Vertex shader file")->required();
  cmd->add_option("--frag", in->fragment_file, "Fragment shader file")->required();
  cmd->add_option("--golden", in->roots.golden, "Golden folder");
  cmd->add_option("--scenes-root", in->roots.scenes, "Scenes folder that golden/ mirrors");
  cmd->add_option("--gpu", in->gpu, "EGL platform");
  cmd->add_flag("--strict", in->strict, "No compiler leniency");
  cmd->add_option("scenes", in->scenes, "The task's grading scenes");
  cmd->callback([in, &exit_code] {
    std::cout << json_text(task_json(grade_task(*in))) << "\n" << std::flush;
    exit_code = 0;
  });
}

}  // namespace

void add_grade_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<GradeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "grade", "Grade a student's glsl/ folder over the grading scenes (exit 1 unless every task passes)");
  cmd->add_option("dir", o->dir, "The submission: torus.vert and the ten fragment shaders")->required();
  cmd->add_option("--out", o->out, "Folder for grade.json (default out/grade/<dir name>)");
  cmd->add_option("--json", o->json_file, "Also write the JSON result to this file");
  cmd->add_option("--timeout", o->limits.timeout_s, "Wall-clock seconds per task before it is killed")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--strict", o->strict, "Compile as written only (no leniency)");
  cmd->add_option("--golden", o->roots.golden, "Golden folder")->capture_default_str();
  cmd->add_option("--scenes-root", o->roots.scenes, "Scenes folder (grading scenes under grading/)")
      ->capture_default_str();
  cmd->add_option("--gpu", o->gpu, "EGL platform: surfaceless, device or device:N")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_grade(*o, std::cout); });
  add_grade_task_command(app, exit_code);
}

}  // namespace sheen::cli

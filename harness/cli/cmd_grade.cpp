// sheen grade DIR...: grade students' glsl/ folders, each task in a child
// process (many: --jobs, --csv, --shard; --merge joins shards; --prepare
// renders the variant goldens first); sheen grade-task (hidden): the child's
// work, its JSON result on stdout (printed before blame too). docs/grading.md.
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <memory>
#include <utility>

#include "cli/commands.h"
#include "grade/grade_batch.h"
#include "grade/grade_limits.h"
#include "grade/grade_run.h"
#include "grade/grade_task.h"
#include "grade/interrupt.h"
#include "grade/rubric.h"
#include "grade/shard_environment.h"
#include "grade/variant_prepare.h"
#include "util/error.h"
#include "util/malloc_policy.h"

namespace sheen::cli {
namespace {

// With SIGXFSZ ignored, a write past a file-size limit (`ulimit -f`) fails
// with EFBIG and is reported as an output error, exit 7, instead of killing
// the process (SIGXFSZ's default action, POSIX signal.h); the task children
// inherit the ignored disposition across exec.
void fail_writes_past_the_file_size_limit() { std::signal(SIGXFSZ, SIG_IGN); }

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
  cmd->add_option("--save", in->save_dir, "Folder for the pictures of failing scenes and one passing one");
  cmd->add_option("--variant-cache", in->variant_cache, "Folder of cached variant goldens (default: memory only)");
  cmd->add_option("--reference-vert", in->reference_vertex_file, "Blame with this reference torus.vert");
  cmd->add_option("--reference-frag", in->reference_fragment_file, "Blame with this reference fragment shader");
  cmd->add_option("scenes", in->scenes, "The task's grading scenes");
  cmd->callback([in, &exit_code] {
    fail_writes_past_the_file_size_limit();
    few_heap_arenas();  // before any thread: a task's address space stays within its floor
    const auto print = [](const TaskGrade& grade) { std::cout << json_text(task_json(grade)) << "\n" << std::flush; };
    in->before_blame = print;
    print(grade_task(*in));
    exit_code = 0;
  });
}

// What the command line asked for, before it is routed to one submission,
// many, or a merge.
struct GradeCommand {
  GradeOptions o;
  std::vector<std::filesystem::path> dirs;
  std::vector<std::filesystem::path> merge;
  bool prepare = false;
  std::string csv;
  std::string shard;
  int jobs = 1;
  std::string timeout = "20";
  std::string memory;  // "" = default_memory_budget()
  std::filesystem::path rubric = default_rubric_file();
};

// --timeout and --memory checked, and the budget shared by `jobs` children.
ChildLimits grade_limits(const GradeCommand& c, int jobs) {
  const double timeout = parse_timeout(c.timeout);
  const std::uint64_t budget = c.memory.empty() ? default_memory_budget() : parse_memory(c.memory);
  return task_limits(timeout, task_memory_limit(budget, jobs));
}

// --prepare: the variant goldens into --variant-cache, or ROOT/variant-cache
// (ROOT = --out, default out/grade), where many submissions look for them.
int run_grade_prepare(const GradeCommand& c) {
  if (!c.dirs.empty() || !c.merge.empty())
    throw sheen::Error(ExitCode::usage, "grade: --prepare takes no submission folders (nor --merge)");
  const std::filesystem::path root = c.o.out.empty() ? std::string("out/grade") : c.o.out;
  const std::filesystem::path dir = c.o.variant_cache.empty() ? root / "variant-cache" : c.o.variant_cache;
  const PreparedVariants p = prepare_variant_goldens(c.o.roots, dir, std::cout);
  std::cout << p.goldens << " variant goldens in " << dir.string() << " (" << p.renders << " rendered now)\n";
  return 0;
}

int run_grade_command(const GradeCommand& c) {
  if (!c.merge.empty() && !c.o.junit_file.empty())
    throw sheen::Error(ExitCode::usage, "--junit: not with --merge (give it to each shard)");
  if (c.prepare) return run_grade_prepare(c);
  if (!c.merge.empty()) return run_grade_merge(c.merge, c.o.out, c.csv, c.o.json_file, std::cout);
  if (c.dirs.empty()) throw sheen::Error(ExitCode::usage, "grade: give a submission folder (or --merge DIR...)");
  GradeOptions base = c.o;
  base.rubric = load_rubric(c.rubric);
  if (c.dirs.size() == 1 && c.csv.empty() && c.shard.empty()) {
    GradeOptions o = base;
    o.dir = c.dirs.front();
    o.limits = grade_limits(c, 1);  // one task at a time
    return run_grade(o, std::cout);
  }
  using Flag = std::pair<const char*, const std::string*>;
  for (const auto& [flag, value] : {Flag{"--json", &c.o.json_file}, Flag{"--gradescope", &c.o.gradescope_file},
                                    Flag{"--html", &c.o.html_file},
                                    Flag{"--summary-md", &c.o.summary_md_file}})
    if (!value->empty()) throw sheen::Error(ExitCode::usage, std::string(flag) + ": only with one submission (no --csv, --shard)");
  BatchOptions b;
  b.dirs = c.dirs;
  b.base = base;
  b.base.limits = grade_limits(c, c.jobs);
  b.csv = c.csv;
  b.junit = c.o.junit_file;
  b.base.junit_file.clear();  // one file for the batch, not one per submission
  b.jobs = c.jobs;
  if (!c.shard.empty()) b.shard = resolve_shard(c.shard);
  b.progress = isatty(STDERR_FILENO) != 0;
  return run_grade_batch(b, std::cout);
}

// An interrupted single submission has no result: nothing is written.
int run_interruptible(const GradeCommand& c) {
  const InterruptHandlers handlers;
  try {
    return run_grade_command(c);
  } catch (const Interrupted& e) {
    std::cerr << "sheen: grade: interrupted by " << signal_name(e.signal())
              << ": the submission was not graded; nothing written\n";
    return 128 + e.signal();
  }
}

}  // namespace

void add_grade_command(CLI::App& app, int& exit_code) {
  auto c = std::make_shared<GradeCommand>();
  GradeOptions* o = &c->o;
  CLI::App* cmd = app.add_subcommand(
      "grade", "Grade students' glsl/ folders over the grading scenes (one: exit 1 unless every task passes)");
  cmd->add_option("dirs", c->dirs, "Submissions: torus.vert and the ten fragment shaders each");
  cmd->add_option("--out", o->out, "Folder for grade.json (default out/grade/<dir name>; many: out/grade)");
  cmd->add_option("--json", o->json_file, "Also write the JSON result to this file (--merge: the combined JSON)");
  cmd->add_option("--gradescope", o->gradescope_file, "Also write Gradescope's results.json here");
  cmd->add_flag("--gradescope-pictures", o->gradescope_pictures,
                "Gradescope's top-level output as HTML with the pictures of each failing task (docs/deploy.md)");
  cmd->add_option("--html", o->html_file, "The HTML report (default OUT/report.html)");
  cmd->add_option("--junit", o->junit_file,
                  "Also write JUnit XML here: a testcase per task and per task-scene (docs/deploy.md)");
  cmd->add_option("--summary-md", o->summary_md_file,
                  "Also write the grade as Markdown here, e.g. $GITHUB_STEP_SUMMARY (one submission)");
  cmd->add_option("--csv", c->csv, "Many submissions: the CSV (default OUT/grades.csv)");
  cmd->add_option("--jobs", c->jobs, "Task children at once, across submissions")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--shard", c->shard, "Grade only slice i of n (i/n, round-robin by position, 1-based; auto or auto/N: from Slurm, Kubernetes or GNU parallel)");
  cmd->add_flag("--prepare", c->prepare,
                "Render every accepted variant's golden once into the variant cache (--variant-cache, or "
                "OUT/variant-cache), for the submissions graded after");
  cmd->add_option("--merge", c->merge, "Join these shard result folders into one CSV and JSON")->expected(1, -1);
  cmd->add_option("--timeout", c->timeout, "CPU seconds a task may use before it is killed (at most 3600)")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--memory", c->memory,
                  "Memory budget of the run in bytes (K, M, G suffixes), divided among --jobs "
                  "(default: half the physical memory)")
      ->type_name("BYTES");
  cmd->add_flag("--strict", o->strict, "Compile as written only (no leniency)");
  cmd->add_option("--golden", o->roots.golden, "Golden folder")->capture_default_str();
  cmd->add_option("--scenes-root", o->roots.scenes, "Scenes folder (grading scenes under grading/)")
      ->capture_default_str();
  cmd->add_option("--gpu", o->gpu, "EGL platform: surfaceless, device or device:N")->capture_default_str();
  cmd->add_option("--rubric", c->rubric, "The rubric: what each outcome of a task costs (JSON)")->capture_default_str();
  cmd->add_option("--variant-cache", o->variant_cache,
                  "Folder of cached variant goldens (default OUT/variant-cache; many: ROOT/variant-cache)");
  cmd->callback([c, &exit_code] {
    fail_writes_past_the_file_size_limit();
    exit_code = run_interruptible(*c);
  });
  add_grade_task_command(app, exit_code);
}

}  // namespace sheen::cli

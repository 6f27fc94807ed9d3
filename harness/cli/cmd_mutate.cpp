// sheen mutate: the mutation benchmark of `sheen check` (docs/sensitivity.md).
// Every mutant of the reference shaders, rendered on its task's scenes and
// judged as check judges; CSVs, kill rates, a plot and summary.md in --out.
// Exit 0 when it ran (a benchmark, not a test: the goal's verdict is in the
// summary), the usual codes for bad options, no context or unwritable output.
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "util/output_dir.h"
#include "mutate/mutant_run.h"
#include "mutate/mutate_csv.h"
#include "mutate/mutate_plot.h"
#include "mutate/mutate_summary.h"
#include "util/atomic_file.h"
#include "util/worker_pool.h"

namespace sheen::cli {
namespace {
namespace fs = std::filesystem;

struct MutateCommandOptions {
  std::vector<std::string> tasks;
  std::vector<std::string> operators;
  int jobs = hardware_threads();
  int sample = 1;
  std::string out = "out/mutate";
  std::string gpu = "surfaceless";
  std::string glsl_dir = data_path("glsl").string();
  GoldenRoots roots;
  bool no_envelope = false;
  bool allow_warn = false;
  std::string gnuplot = "gnuplot";
};

std::vector<MutationOperator> parse_operators(const std::vector<std::string>& names) {
  std::vector<MutationOperator> ops;
  for (const std::string& name : names) {
    const auto op = parse_operator(name);
    if (!op) {
      std::string known;
      for (MutationOperator o : kAllMutationOperators) known += std::string(known.empty() ? "" : ", ") + operator_name(o);
      throw Error(ExitCode::usage, fmt::format("--operators {}: no such operator ({})", name, known));
    }
    ops.push_back(*op);
  }
  return ops;
}

// The command line as docs/sensitivity.md quotes it.
std::string command_line(const MutateCommandOptions& o) {
  std::string c = "build/sheen mutate";
  for (const auto& t : o.tasks) c += " --tasks " + t;
  for (const auto& op : o.operators) c += " --operators " + op;
  if (o.sample > 1) c += fmt::format(" --sample {}", o.sample);
  if (o.gpu != "surfaceless") c += " --gpu " + o.gpu;
  if (o.no_envelope) c += " --no-envelope";
  if (o.allow_warn) c += " --allow-warn";
  return c + fmt::format(" --jobs {}", o.jobs);
}

int run_mutate(const MutateCommandOptions& c, std::ostream& out) {
  MutateOptions o;
  o.tasks = c.tasks;
  o.operators = parse_operators(c.operators);
  o.jobs = c.jobs;
  o.sample = c.sample;
  o.gpu = parse_gpu_selection(c.gpu);
  o.glsl_dir = c.glsl_dir;
  o.roots = c.roots;
  o.ignore_envelope = c.no_envelope;
  o.allow_warn = c.allow_warn;
  check_task_names(o);
  const fs::path dir = c.out;
  make_output_dir(dir);
  const MutateRun run = run_mutants(o, out);
  write_mutants_csv(dir / "mutants.csv", run.mutants);
  write_mutant_summary_csv(dir / "mutant_summary.csv", run.mutants);
  write_kill_rates_csv(dir / "kill_rates.csv", run.mutants);
  const std::string summary = mutate_summary(run, command_line(c));
  write_text_file(dir / "summary.md", summary);
  out << summary << write_mutate_plot(run.mutants, dir, c.gnuplot) << "\n"
      << fmt::format("wrote {}/mutants.csv, mutant_summary.csv, kill_rates.csv, summary.md\n", c.out);
  return 0;
}

}  // namespace

void add_mutate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MutateCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mutate", "Mutation benchmark: how many visible shader changes fail `sheen check` (docs/sensitivity.md)");
  cmd->add_option("--tasks", o->tasks, "Targets to mutate: 02, 02_diffuse, torus.vert (default: all)");
  cmd->add_option("--operators", o->operators, "Operators: constant_scale, operator_swap, term_drop, call_removal, "
                                               "swizzle_permute, comparison_flip, sign_flip (default: all)");
  cmd->add_option("--jobs", o->jobs, "Worker threads, one GL context each")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--sample", o->sample, "Every k-th mutant of the selection (quick runs)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--out", o->out, "Folder for the CSVs, the plot and summary.md")->capture_default_str();
  cmd->add_option("--gpu", o->gpu, "EGL platform: surfaceless, device or device:N (as check)")->capture_default_str();
  cmd->add_option("--glsl", o->glsl_dir, "Folder of the reference shaders")->capture_default_str();
  cmd->add_option("--golden", o->roots.golden, "Golden folder")->capture_default_str();
  cmd->add_option("--scenes-root", o->roots.scenes, "Scenes folder that golden/ mirrors")->capture_default_str();
  cmd->add_flag("--no-envelope", o->no_envelope, "Judge without the goldens' tolerance envelopes (as check)");
  cmd->add_flag("--allow-warn", o->allow_warn, "A WARN does not fail check (as check --allow-warn): kills count FAILs only");
  cmd->add_option("--gnuplot", o->gnuplot, "gnuplot program for the plot")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_mutate(*o, std::cout); });
}

}  // namespace sheen::cli

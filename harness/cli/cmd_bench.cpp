// sheen bench: sweep grid steps, MSAA samples and image size over the task
// scenes against the exact reference (bench.csv, plots, summary.md), or with
// --suite time the whole scene suite with and without resource reuse and
// skipping. docs/benchmarks.md, "sheen bench" and "Skipping pays".
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "bench/bench_report.h"
#include "bench/bench_run.h"
#include "bench/machine_info.h"
#include "bench/suite_timing.h"
#include "util/atomic_file.h"
#include "cli/commands.h"
#include "cli/render_job.h"
#include "golden/golden_paths.h"
#include "util/data_dir.h"

namespace sheen::cli {
namespace {
namespace fs = std::filesystem;

struct BenchOptions {
  RenderJobOptions job;
  std::vector<std::string> scenes;  // task scenes (sweep) or scene files/folders (--suite)
  std::string out = "out/bench";
  bool quick = false;
  bool suite = false;
  int runs = 0;           // 0: the mode's default
  int exact_samples = 0;  // 0: the mode's default
  std::vector<std::string> sizes;  // "WxH"
  std::string gnuplot = "gnuplot";
};

ImageSize parse_size(const std::string& text) {
  const auto x = text.find('x');
  try {
    if (x != std::string::npos) {
      const ImageSize size{std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
      if (size.width > 0 && size.height > 0) return size;
    }
  } catch (const std::exception&) {
  }
  throw Error(ExitCode::usage, fmt::format("--size '{}': expected WIDTHxHEIGHT, e.g. 640x480", text));
}

SweepSpec sweep_spec(const BenchOptions& o) {
  const fs::path tasks = data_path("scenes/tasks");
  SweepSpec spec = o.quick ? quick_sweep(tasks) : full_sweep(tasks);
  if (!o.scenes.empty()) spec.tasks.assign(o.scenes.begin(), o.scenes.end());
  if (!o.sizes.empty()) spec.sizes.clear();
  for (const auto& s : o.sizes) spec.sizes.push_back(parse_size(s));
  if (o.runs > 0) spec.runs = o.runs;
  if (o.exact_samples > 0) spec.exact_samples = o.exact_samples;
  return spec;
}

fs::path make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(ExitCode::output, fmt::format("{}: cannot create directory: {}", dir.string(), ec.message()));
  return dir;
}

int run_sweep_command(const BenchOptions& o, std::ostream& out) {
  const SweepSpec spec = sweep_spec(o);
  AssetLibrary assets(asset_options(o.job));
  GlRenderer renderer(parse_gpu_selection(o.job.gpu), assets);
  const std::string machine = machine_line(renderer.driver());
  out << machine << std::endl;
  SweepContext ctx{assets, renderer, o.job.glsl_dir, make_dir(fs::path(o.out) / "images"), &out};
  const SweepResult result = run_sweep(spec, ctx);
  if (!result.exact_status.empty()) out << "errors n/a: " << result.exact_status << "\n";
  const BenchReport report = write_bench_report(result, spec, o.out, machine, o.gnuplot);
  out << report.summary_markdown << report.plot_message << "\n"
      << fmt::format("wrote {}/bench.csv, summary.md\n", o.out);
  return 0;
}

int run_suite_command(const BenchOptions& o, std::ostream& out) {
  SuiteRequest request;
  request.scene_files = collect_scene_files(o.scenes, GoldenRoots{}.scenes);
  request.glsl_dir = o.job.glsl_dir;
  request.gpu = parse_gpu_selection(o.job.gpu);
  request.assets = asset_options(o.job);
  request.runs = o.runs > 0 ? o.runs : 3;
  const SuiteTiming cached = time_suite(request, true);
  const SuiteTiming uncached = time_suite(request, false);
  std::string driver_text;
  {
    AssetLibrary assets(request.assets);
    driver_text = machine_line(GlRenderer(request.gpu, assets).driver());
  }
  const std::string md = fmt::format("# sheen bench --suite\n\n{}\n\n{}", driver_text, suite_markdown(cached, uncached));
  write_text_file(make_dir(o.out) / "suite.md", md);
  out << md << fmt::format("wrote {}/suite.md\n", o.out);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Sweep grid, MSAA and size against the exact reference; --suite: time the scene suite with/without caching");
  cmd->add_option("scenes", o->scenes,
                  "Task scenes to sweep (default scenes/tasks/*.json); with --suite scene files or folders (default scenes/)");
  cmd->add_option("--out", o->out, "Folder for bench.csv, the plots, summary.md, images/ (or suite.md)")
      ->capture_default_str();
  cmd->add_flag("--quick", o->quick, "A small sweep: 3 tasks, 160x120, 3 grids, MSAA 1 and 4, 1 run");
  cmd->add_flag("--suite", o->suite, "Time the scene suite with and without reuse/skipping and the first-frame split");
  cmd->add_option("--runs", o->runs, "Timed runs per point (median); default 5, --quick 1, --suite 3")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--exact-samples", o->exact_samples, "Exact reference samples per pixel axis (default 4, --quick 2)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--size", o->sizes, "Image size WIDTHxHEIGHT to sweep (repeatable; replaces the defaults)");
  cmd->add_option("--gnuplot", o->gnuplot, "gnuplot program (name in PATH or path)")->capture_default_str();
  cmd->add_option("--glsl", o->job.glsl_dir, "Directory the scenes' shader names are resolved in")->capture_default_str();
  cmd->add_option("--gpu", o->job.gpu, "EGL platform: surfaceless, device or device:N")->capture_default_str();
  cmd->add_option("--assets", o->job.assets_dir, "Folder of the course's images for course asset names");
  cmd->callback([o, &exit_code] {
    exit_code = o->suite ? run_suite_command(*o, std::cout) : run_sweep_command(*o, std::cout);
  });
}

}  // namespace sheen::cli

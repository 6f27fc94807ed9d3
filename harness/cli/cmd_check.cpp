// sheen check [SCENE|DIR ...] : render every scene on the GPU in one
// GlRenderer and judge each against its golden under the scene's tolerances.
// docs/golden.md, "sheen check".
#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "golden/check_compare.h"
#include "golden/check_report.h"
#include "golden/golden_paths.h"
#include "golden/golden_store.h"
#include "image/image_io.h"
#include "report/check_junit.h"

namespace sheen::cli {
namespace {
namespace fs = std::filesystem;

struct CheckOptions {
  RenderJobOptions job;
  std::vector<std::string> scenes;
  std::string out = "out/check";
  GoldenRoots roots;
  bool no_envelope = false;  // judge without the goldens' tolerance envelopes
  std::string junit;         // --junit: JUnit XML here ("" none)
  bool allow_warn = false;   // WARN passes (exit 0); by default it fails the run
};

struct CheckContext {
  const CheckOptions& options;
  GlRenderer& renderer;
};

GlRenderOutput timed_render(CheckContext& ctx, const Scene& scene, SceneCheck& check) {
  const auto start = std::chrono::steady_clock::now();
  GlRenderOutput result = ctx.renderer.render(scene, shaders_for(scene, ctx.options.job));
  check.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void judge(CheckContext& ctx, const fs::path& file, SceneCheck& check) {
  const fs::path dir = fs::path(ctx.options.out) / check.relative;
  clear_check_artefacts(dir);
  const Scene scene = load_scene(file);
  check.tolerances = scene.tolerances;
  const GoldenPaths paths = golden_paths(file, scene.format, ctx.options.roots);
  const GlRenderOutput gpu = timed_render(ctx, scene, check);
  const StoredGolden golden = read_golden(paths);
  if (!golden.image) {
    check.missing_golden = true;
    check.status = fmt::format("no golden {}: make it with `build/sheen golden {}`", paths.image.string(),
                               file.string());
    write_check_images(dir, scene.format, gpu.image, nullptr, check.tolerances);
    return;
  }
  const ImageF* envelope = check_envelope(golden, ctx.options.no_envelope);
  check.envelope = envelope != nullptr;
  check.metrics = compare_with_golden(golden, gpu.image, check.tolerances, envelope);
  check.verdict = check.metrics->verdict;
  if (check.verdict != Verdict::pass)
    write_check_images(dir, scene.format, gpu.image, &*golden.image, check.tolerances, envelope);
}

// A failure inside one scene (its file, shaders, compile, GL error, size)
// fails that scene only; losing the context stops the run.
SceneCheck check_scene(CheckContext& ctx, const fs::path& file, const nlohmann::json& driver) {
  SceneCheck check;
  check.scene_file = file.string();
  check.relative = file.stem().string();
  try {
    check.relative = golden_paths(file, OutputFormat::png, ctx.options.roots).relative;
    judge(ctx, file, check);
  } catch (const Error& e) {
    if (e.code() == ExitCode::no_context) throw;
    check.verdict = Verdict::fail;
    check.status = e.what();
  }
  if (check.verdict != Verdict::pass) {
    nlohmann::json j = scene_check_json(check);
    j["driver"] = driver;
    write_json_file(fs::path(ctx.options.out) / check.relative / "result.json", j);
  }
  return check;
}

std::string update_command(const CheckOptions& o, const std::vector<SceneCheck>& failed) {
  std::string command = "build/sheen golden --update";
  const GoldenRoots defaults;
  if (o.roots.golden != defaults.golden) command += " --golden " + o.roots.golden.string();
  if (o.roots.scenes != defaults.scenes) command += " --scenes-root " + o.roots.scenes.string();
  for (const auto& c : failed) command += " " + fs::path(c.scene_file).lexically_proximate(fs::current_path()).string();
  return command;
}

void print_outcome(const CheckOptions& o, const std::vector<SceneCheck>& checks, std::ostream& out) {
  std::vector<SceneCheck> failed;  // by their pictures (or no golden): an update can fix those
  std::size_t warned = 0, failures = 0;
  for (const auto& c : checks) {
    if (c.verdict != Verdict::pass) out << fmt::format("  {}: {}\n", c.relative, check_detail(c));
    if (!check_passes(c.verdict, o.allow_warn) && (c.metrics || c.missing_golden)) failed.push_back(c);
    if (c.verdict == Verdict::fail) ++failures;
    if (c.verdict == Verdict::warn) ++warned;
  }
  out << fmt::format("{} scenes: {} PASS, {} WARN, {} FAIL; results in {}\n", checks.size(),
                     checks.size() - failures - warned, warned, failures,
                     (fs::path(o.out) / "results.json").string());
  if (!failed.empty())
    out << "If the goldens are what is out of date, update them with:\n  " << update_command(o, failed) << "\n";
}

int run_check(const CheckOptions& o, std::ostream& out) {
  const auto files = collect_golden_scene_files(o.scenes, o.roots);
  AssetLibrary assets(asset_options(o.job));
  GlRendererOptions gl_options;
  gl_options.reuse = !o.job.no_cache;
  gl_options.skip_unused = !o.job.no_cache;
  GlRenderer renderer(parse_gpu_selection(o.job.gpu), assets, gl_options);
  const nlohmann::json driver = driver_json(renderer.driver());
  out << driver_line(renderer.driver()) << "\n" << check_table_header() << "\n";
  CheckContext ctx{o, renderer};
  std::vector<SceneCheck> checks;
  nlohmann::json results = nlohmann::json::array();
  for (const auto& file : files) {
    checks.push_back(check_scene(ctx, file, driver));
    out << check_table_row(checks.back()) << "\n" << std::flush;
    results.push_back(scene_check_json(checks.back()));
  }
  bool passed = true;
  for (const auto& c : checks) passed = passed && check_passes(c.verdict, o.allow_warn);
  write_json_file(fs::path(o.out) / "results.json", {{"driver", driver}, {"passed", passed}, {"scenes", results}});
  if (!o.junit.empty()) write_junit_file(o.junit, "sheen check", {check_junit_suite(checks, o.out, !o.allow_warn)});
  print_outcome(o, checks, out);
  return passed ? 0 : 1;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Render scenes on the GPU and compare each with its golden (exit 1 if any FAILs or WARNs)");
  cmd->add_option("scenes", o->scenes, "Scene files or folders (default: every scene under --scenes-root)");
  cmd->add_option("--out", o->out, "Folder for results.json and the artefacts of non-PASS scenes")
      ->capture_default_str();
  cmd->add_option("--golden", o->roots.golden, "Golden folder")->capture_default_str();
  cmd->add_option("--scenes-root", o->roots.scenes, "Scenes folder that golden/ mirrors")->capture_default_str();
  cmd->add_flag("--no-envelope", o->no_envelope,
                "Ignore the goldens' tolerance envelopes (docs/tolerances.md): today's fixed thresholds only");
  cmd->add_option("--junit", o->junit, "Also write JUnit XML here: one testcase per scene (docs/deploy.md)");
  cmd->add_flag("--allow-warn", o->allow_warn, "Exit 0 when scenes WARN (by default a WARN fails the run, as a FAIL)");
  add_shader_options(*cmd, o->job);
  add_gpu_options(*cmd, o->job);
  cmd->callback([o, &exit_code] { exit_code = run_check(*o, std::cout); });
}

}  // namespace sheen::cli

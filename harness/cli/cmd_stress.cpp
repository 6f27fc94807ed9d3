// sheen stress [SCENE|DIR ...]: extreme scenes on the GPU and both references,
// each checked for non-finite values, GPU vs raster reference, raster vs exact
// reference within the predicted tessellation error. docs/stress.md.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "golden/check_report.h"
#include "golden/golden_paths.h"
#include "stress/stress_report.h"
#include "util/data_dir.h"

namespace sheen::cli {
namespace {
namespace fs = std::filesystem;

struct StressOptions {
  std::vector<std::string> scenes;
  std::string out = "out/stress";
  RenderJobOptions job;  // --glsl, --gpu, --assets
};

std::vector<fs::path> stress_files(const StressOptions& o) {
  const fs::path suite = data_path("scenes/stress");
  return collect_scene_files(o.scenes.empty() ? std::vector<std::string>{suite.string()} : o.scenes, suite);
}

SceneStress run_one(const fs::path& file, StressRenderers& renderers, const fs::path& out) {
  const fs::path dir = out / file.stem();
  clear_stress_artefacts(dir);
  SceneStress s = stress_scene(file, renderers);
  if (!s.passed()) write_stress_artefacts(dir, s);
  s.images = {};  // the pictures of a 4096 x 4096 scene are large: keep none
  return s;
}

int run_stress(const StressOptions& o, std::ostream& out) {
  const auto files = stress_files(o);
  AssetLibrary assets(asset_options(o.job));
  GlRenderer gpu(parse_gpu_selection(o.job.gpu), assets);
  StressRenderers renderers{gpu, assets, o.job.glsl_dir};
  const nlohmann::json driver = driver_json(gpu.driver());
  out << driver_line(gpu.driver()) << "\n" << stress_table_header() << "\n";
  std::vector<SceneStress> results;
  nlohmann::json scenes = nlohmann::json::array();
  for (const auto& file : files) {
    results.push_back(run_one(file, renderers, o.out));
    out << stress_table_row(results.back()) << "\n" << std::flush;
    scenes.push_back(stress_json(results.back()));
  }
  std::size_t failures = 0;
  for (const auto& s : results) {
    if (s.passed()) continue;
    ++failures;
    out << stress_failure_lines(s);
  }
  const fs::path summary = fs::path(o.out) / "results.json";
  write_json_file(summary, {{"driver", driver}, {"passed", failures == 0}, {"scenes", scenes}});
  out << fmt::format("{} scenes: {} PASS, {} FAIL; results in {}\n", results.size(), results.size() - failures,
                     failures, summary.string());
  return failures == 0 ? 0 : 1;
}

}  // namespace

void add_stress_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<StressOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stress", "Render extreme scenes on the GPU and both references; check them finite and within tolerance (exit 1 if any FAILs)");
  cmd->add_option("scenes", o->scenes, "Scene files or folders (default: scenes/stress)");
  cmd->add_option("--out", o->out, "Folder for results.json and the artefacts of failing scenes")->capture_default_str();
  cmd->add_option("--glsl", o->job.glsl_dir, "Directory the scenes' shader names are resolved in (GPU only)")
      ->capture_default_str();
  cmd->add_option("--assets", o->job.assets_dir, "Folder of the course's images for course asset names");
  cmd->add_option("--gpu", o->job.gpu, "EGL platform: surfaceless, device or device:N")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_stress(*o, std::cout); });
}

}  // namespace sheen::cli

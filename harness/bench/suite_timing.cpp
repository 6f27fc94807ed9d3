#include "bench/suite_timing.h"

#include <fmt/format.h>

#include <chrono>

#include "bench/median.h"
#include "scene/scene_file.h"

namespace sheen {
namespace {

using Clock = std::chrono::steady_clock;

struct SuiteRun {
  double total_ms = 0;
  FrameSplit first;
  int failed = 0;
  int textures_uploaded = 0;
};

SuiteRun run_once(const SuiteRequest& request, bool cache) {
  SuiteRun run;
  const auto start = Clock::now();
  AssetLibrary assets(request.assets);
  GlRenderer renderer(request.gpu, assets, GlRendererOptions{cache, cache});
  run.first.context = renderer.context_ms();
  bool first = true;
  for (const auto& file : request.scene_files) {
    try {
      const Scene scene = load_scene(file);
      const RenderStats s = renderer.render(scene, load_shader_pair(scene, request.glsl_dir)).stats;
      run.textures_uploaded += s.textures_uploaded;
      if (first) run.first = {run.first.context, s.compile_ms, s.build_ms, s.upload_ms, s.draw_ms, s.readback_ms};
      first = false;
    } catch (const Error& e) {
      if (e.code() == ExitCode::no_context) throw;
      ++run.failed;  // as `sheen check`: the scene fails, the run goes on
    }
  }
  run.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return run;
}

template <class Field>
double median_of(const std::vector<SuiteRun>& runs, Field field) {
  std::vector<double> values;
  for (const SuiteRun& r : runs) values.push_back(field(r));
  return median(std::move(values));
}

std::string split_line(const FrameSplit& f) {
  return fmt::format("context {:.1f}, compile + link {:.1f}, building textures {:.1f}, upload {:.1f}, draw {:.1f}, "
                     "readback {:.1f} ms",
                     f.context, f.compile, f.build, f.upload, f.draw, f.readback);
}

}  // namespace

SuiteTiming time_suite(const SuiteRequest& request, bool cache) {
  std::vector<SuiteRun> runs;
  for (int i = 0; i < request.runs; ++i) runs.push_back(run_once(request, cache));
  SuiteTiming t;
  t.cache = cache;
  t.scenes = static_cast<int>(request.scene_files.size());
  t.failed = runs.empty() ? 0 : runs.back().failed;
  for (const SuiteRun& r : runs) t.runs_ms.push_back(r.total_ms);
  t.median_ms = median(t.runs_ms);
  t.textures_uploaded = median_of(runs, [](const SuiteRun& r) { return double(r.textures_uploaded); });
  t.first_frame = {median_of(runs, [](const SuiteRun& r) { return r.first.context; }),
                   median_of(runs, [](const SuiteRun& r) { return r.first.compile; }),
                   median_of(runs, [](const SuiteRun& r) { return r.first.build; }),
                   median_of(runs, [](const SuiteRun& r) { return r.first.upload; }),
                   median_of(runs, [](const SuiteRun& r) { return r.first.draw; }),
                   median_of(runs, [](const SuiteRun& r) { return r.first.readback; })};
  return t;
}

std::string suite_markdown(const SuiteTiming& cached, const SuiteTiming& uncached) {
  std::string md = "| mode | scenes | failed | median s | runs s | textures uploaded per run |\n|---|---|---|---|---|---|\n";
  for (const SuiteTiming* t : {&cached, &uncached}) {
    std::string runs;
    for (double ms : t->runs_ms) runs += fmt::format("{}{:.3f}", runs.empty() ? "" : " ", ms / 1000);
    md += fmt::format("| {} | {} | {} | {:.3f} | {} | {:.0f} |\n", t->cache ? "reuse + skip (default)" : "--no-cache",
                      t->scenes, t->failed, t->median_ms / 1000, runs, t->textures_uploaded);
  }
  md += fmt::format("\nratio --no-cache / default: {:.2f}\n\n", uncached.median_ms / cached.median_ms);
  md += fmt::format("first frame, default: {}\n\nfirst frame, --no-cache: {}\n", split_line(cached.first_frame),
                    split_line(uncached.first_frame));
  return md;
}

}  // namespace sheen

#include "bench/bench_run.h"

#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "bench/median.h"
#include "compare/compare.h"
#include "cpu/cpu_renderer.h"
#include "exact/exact_renderer.h"
#include "image/image_io.h"
#include "scene/scene_file.h"

namespace sheen {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Timed {
  ImageF image;  // of the last run
  double wall_ms = 0;
  std::optional<double> timer_ms;
};

Timed time_gpu(SweepContext& ctx, const Scene& scene, const ShaderPair& shaders, int runs) {
  ctx.gpu.render(scene, shaders);  // warm-up: grid upload, framebuffer, llvmpipe's JIT
  std::vector<double> wall;
  std::vector<std::optional<double>> timer;
  Timed t;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    GlRenderOutput out = ctx.gpu.render(scene, shaders);
    wall.push_back(ms_since(start));
    timer.push_back(out.stats.gpu_ms);
    t.image = std::move(out.image);
  }
  t.wall_ms = median(wall);
  t.timer_ms = median(timer);
  return t;
}

Timed time_cpu(SweepContext& ctx, const Scene& scene, int runs) {
  std::vector<double> wall;
  Timed t;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    t.image = render_cpu(scene, ctx.assets);
    wall.push_back(ms_since(start));
  }
  t.wall_ms = median(wall);
  return t;
}

// The exact renderer may not exist yet (it refuses with an Error): the
// sweep goes on with n/a errors and says why, never with made-up ones.
std::optional<ImageF> exact_reference(SweepContext& ctx, const Scene& scene, int samples, std::string& status) {
  try {
    const auto start = Clock::now();
    ExactRenderOptions options;
    options.samples_per_axis = samples;
    ImageF image = render_exact(scene, ctx.assets, options);
    if (ctx.progress)
      *ctx.progress << fmt::format("  exact {} {}x{}: {:.0f} ms\n", scene.name, scene.width, scene.height,
                                   ms_since(start))
                    << std::flush;
    if (!ctx.images_dir.empty())
      write_image(ctx.images_dir / fmt::format("{}_{}x{}_exact.exr", scene.name, scene.width, scene.height), image);
    return image;
  } catch (const Error& e) {
    if (status.empty()) status = e.what();
    return std::nullopt;
  }
}

std::optional<ErrorStats> error_or_na(const std::optional<ImageF>& exact, const ImageF& image) {
  if (!exact) return std::nullopt;
  return error_against(*exact, image);
}

void sweep_grid(SweepContext& ctx, const SweepSpec& spec, const Scene& sized, const ShaderPair& shaders,
                const std::optional<ImageF>& exact, const GridSteps& grid, std::vector<BenchRow>& rows) {
  Scene scene = sized;
  scene.steps_u = grid.steps_u;
  scene.steps_v = grid.steps_v;
  scene.msaa_samples = 1;  // the CPU raster reference has no MSAA
  const Timed cpu = time_cpu(ctx, scene, spec.runs);
  const std::optional<ErrorStats> cpu_error = error_or_na(exact, cpu.image);
  const std::size_t first = rows.size();
  for (int msaa : spec.msaa) {
    if (msaa > ctx.gpu.max_samples()) continue;  // run_sweep says so once
    scene.msaa_samples = msaa;
    const Timed gpu = time_gpu(ctx, scene, shaders, spec.runs);
    rows.push_back({scene.name, {scene.width, scene.height}, grid, msaa, gpu.wall_ms, gpu.timer_ms, cpu.wall_ms,
                    error_or_na(exact, gpu.image), cpu_error});
  }
  if (ctx.progress && rows.size() > first)
    *ctx.progress << fmt::format("  {} {}x{} grid {}: cpu {:.1f} ms, gpu (msaa {}) {:.1f} ms\n", scene.name,
                                 scene.width, scene.height, grid_label(grid), cpu.wall_ms, rows.back().msaa,
                                 rows.back().gpu_wall_ms)
                  << std::flush;
}

}  // namespace

ErrorStats error_against(const ImageF& exact, const ImageF& result) {
  const CompareResult c = compare_images(exact, result, Tolerances{}, 3);
  return {c.max_error, c.rmse, c.psnr};
}

SweepResult run_sweep(const SweepSpec& spec, SweepContext& ctx) {
  SweepResult result;
  for (int msaa : spec.msaa)
    if (msaa > ctx.gpu.max_samples())
      result.skipped_msaa += fmt::format("MSAA {} skipped: the driver's GL_MAX_SAMPLES is {}. ", msaa,
                                         ctx.gpu.max_samples());
  for (const auto& file : spec.tasks) {
    const Scene task = load_scene(file);
    const ShaderPair shaders = load_shader_pair(task, ctx.glsl_dir);
    for (const ImageSize& size : spec.sizes) {
      Scene sized = task;
      sized.width = size.width;
      sized.height = size.height;
      const std::optional<ImageF> exact = exact_reference(ctx, sized, spec.exact_samples, result.exact_status);
      for (const GridSteps& grid : spec.grids) sweep_grid(ctx, spec, sized, shaders, exact, grid, result.rows);
    }
  }
  return result;
}

}  // namespace sheen

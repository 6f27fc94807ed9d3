#pragma once
// One point of the `sheen bench` sweep: a task at one size, grid and MSAA
// count, with its times and its error against the exact reference.
#include <optional>
#include <string>

#include "bench/sweep.h"

namespace sheen {

// Against the exact float image, over all pixels, RGB (compare_images).
struct ErrorStats {
  double max = 0;
  double rmse = 0;
  double psnr = 0;  // +inf if identical
};

struct BenchRow {
  std::string task;  // scene name, e.g. "06_bump_lit"
  ImageSize size;
  GridSteps grid;
  int msaa = 1;
  double gpu_wall_ms = 0;               // median wall time of GlRenderer::render
  std::optional<double> gpu_timer_ms;   // median GL_TIME_ELAPSED; empty: n/a
  double cpu_ms = 0;                    // median render_cpu, always 1 sample
  std::optional<ErrorStats> gpu_error;  // empty: no exact reference (n/a)
  std::optional<ErrorStats> cpu_error;  // the 1-sample raster's, for every msaa
};

}  // namespace sheen

#pragma once
// Runs the `sheen bench` sweep: per task and size one exact reference
// (exact/exact_renderer.h), reused for every grid and MSAA point; per grid the
// CPU raster reference (1 sample, `runs` times); per MSAA count the GPU
// (one warm-up render, then `runs` timed ones). Errors by compare_images.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "assets/asset_library.h"
#include "bench/bench_row.h"
#include "bench/sweep.h"
#include "gl/gl_renderer.h"

namespace sheen {

struct SweepContext {
  AssetLibrary& assets;
  GlRenderer& gpu;
  std::filesystem::path glsl_dir;
  std::filesystem::path images_dir;  // exact references as EXR; empty: none written
  std::ostream* progress = nullptr;  // one line per task, size and grid
};

struct SweepResult {
  std::vector<BenchRow> rows;  // task, size, grid, msaa order
  // Empty if every exact render worked, else the first failure's message
  // (its points have n/a errors).
  std::string exact_status;
  std::string skipped_msaa;  // MSAA counts above the driver's GL_MAX_SAMPLES, said
};

SweepResult run_sweep(const SweepSpec& spec, SweepContext& context);

// max / RMSE / PSNR of result's RGB against the exact image (compare_images).
ErrorStats error_against(const ImageF& exact, const ImageF& result);

}  // namespace sheen

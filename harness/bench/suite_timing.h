#pragma once
// "Skipping pays" (docs/benchmarks.md): `check`-like rendering of a whole
// scene suite in one process, each run with a fresh AssetLibrary and
// GlRenderer (so the context and the first frame are paid every run), with
// GlRendererOptions reuse + skip_unused on (cache) or off (--no-cache).
#include <filesystem>
#include <string>
#include <vector>

#include "assets/asset_library.h"
#include "gl/gl_renderer.h"

namespace sheen {

// The first frame of a run, by stage (ms); medians over the runs.
struct FrameSplit {
  double context = 0, compile = 0, build = 0, upload = 0, draw = 0, readback = 0;
};

struct SuiteTiming {
  bool cache = true;
  int scenes = 0;
  int failed = 0;                // scenes whose shaders or render raised an Error
  std::vector<double> runs_ms;   // whole suite, context included
  double median_ms = 0;
  FrameSplit first_frame;
  double textures_uploaded = 0;  // per run (median)
};

struct SuiteRequest {
  std::vector<std::filesystem::path> scene_files;
  std::filesystem::path glsl_dir;
  GpuSelection gpu;
  AssetOptions assets;
  int runs = 3;
};

SuiteTiming time_suite(const SuiteRequest& request, bool cache);

// Markdown: the with/without table and the first-frame split of each.
std::string suite_markdown(const SuiteTiming& cached, const SuiteTiming& uncached);

}  // namespace sheen

#pragma once
// What `sheen bench` sweeps (docs/benchmarks.md, "sheen bench"): task scenes x
// image sizes x torus grids x MSAA sample counts, each point rendered `runs`
// times on the GPU.
#include <filesystem>
#include <string>
#include <vector>

namespace sheen {

struct GridSteps {
  int steps_u = 80;
  int steps_v = 40;
};

struct ImageSize {
  int width = 640;
  int height = 480;
};

struct SweepSpec {
  std::vector<std::filesystem::path> tasks;  // scene files
  std::vector<ImageSize> sizes;
  std::vector<GridSteps> grids;
  std::vector<int> msaa;
  int runs = 5;           // GPU renders per point (median); the CPU reference too
  int exact_samples = 4;  // N x N samples per pixel of the exact reference
};

// Every task scene, 320x240 and 640x480, grids 10x5 .. 640x320 (doubling),
// MSAA 1, 4, 8, 5 runs.
SweepSpec full_sweep(const std::filesystem::path& tasks_dir);
// Three tasks, 160x120, grids 20x10, 80x40, 320x160, MSAA 1 and 4, 1 run.
SweepSpec quick_sweep(const std::filesystem::path& tasks_dir);

std::string grid_label(const GridSteps& grid);  // "80x40"
std::string size_label(const ImageSize& size);  // "640x480"

// The course's grid (original-harness.md, "Geometry and draw").
inline constexpr GridSteps kCourseGrid{80, 40};
// The error budget `sheen bench` answers against: one 8-bit step, RMSE.
inline constexpr double kRmseBudget = 1.0 / 255.0;

}  // namespace sheen

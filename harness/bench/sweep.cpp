#include "bench/sweep.h"

#include <fmt/format.h>

#include <algorithm>

#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> task_files(const fs::path& tasks_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(tasks_dir, ec))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  if (ec || files.empty())
    throw Error(ExitCode::input, fmt::format("{}: no task scenes (*.json) to benchmark", tasks_dir.string()));
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

SweepSpec full_sweep(const fs::path& tasks_dir) {
  SweepSpec spec;
  spec.tasks = task_files(tasks_dir);
  spec.sizes = {{320, 240}, {640, 480}};
  for (int u = 10; u <= 640; u *= 2) spec.grids.push_back({u, u / 2});
  spec.msaa = {1, 4, 8};
  return spec;
}

SweepSpec quick_sweep(const fs::path& tasks_dir) {
  SweepSpec spec;
  const std::vector<fs::path> all = task_files(tasks_dir);
  // Flat colour, a decal, and bumps + reflection: the three kinds of error.
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{8}})
    if (i < all.size()) spec.tasks.push_back(all[i]);
  spec.sizes = {{160, 120}};
  spec.grids = {{20, 10}, kCourseGrid, {320, 160}};
  spec.msaa = {1, 4};
  spec.runs = 1;
  spec.exact_samples = 2;
  return spec;
}

std::string grid_label(const GridSteps& grid) { return fmt::format("{}x{}", grid.steps_u, grid.steps_v); }
std::string size_label(const ImageSize& size) { return fmt::format("{}x{}", size.width, size.height); }

}  // namespace sheen

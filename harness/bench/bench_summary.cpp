#include "bench/bench_summary.h"

#include <fmt/format.h>

#include <algorithm>

#include "bench/median.h"

namespace sheen {

namespace {

bool same_point(const BenchRow& row, const std::string& task, const ImageSize& size) {
  return row.task == task && row.size.width == size.width && row.size.height == size.height;
}

bool is_course_point(const BenchRow& row) {
  return row.grid.steps_u == kCourseGrid.steps_u && row.grid.steps_v == kCourseGrid.steps_v && row.msaa == 1;
}

TaskSummary summarize_one(const std::vector<BenchRow>& rows, const std::string& task, const ImageSize& size) {
  TaskSummary s{task, size, std::nullopt, std::nullopt};
  for (const BenchRow& row : rows) {
    if (!same_point(row, task, size)) continue;
    if (is_course_point(row)) s.course = row;
    if (!row.gpu_error || row.gpu_error->rmse >= kRmseBudget) continue;
    if (!s.cheapest || row.gpu_wall_ms < s.cheapest->gpu_wall_ms) s.cheapest = row;
  }
  return s;
}

std::string point_label(const BenchRow& row) { return fmt::format("{} x{}", grid_label(row.grid), row.msaa); }

std::string rmse_text(const std::optional<ErrorStats>& e) { return e ? fmt::format("{:.5f}", e->rmse) : "n/a"; }

std::string cheapest_cells(const TaskSummary& s) {
  if (!s.cheapest) return s.course && s.course->gpu_error ? "none under budget | | " : "n/a | n/a | n/a";
  return fmt::format("{} | {:.2f} | {}", point_label(*s.cheapest), s.cheapest->gpu_wall_ms,
                     rmse_text(s.cheapest->gpu_error));
}

std::string course_cells(const TaskSummary& s) {
  if (!s.course) return "not swept | | | | ";
  const BenchRow& c = *s.course;
  const std::string max = c.gpu_error ? fmt::format("{:.4f}", c.gpu_error->max) : "n/a";
  const std::string psnr = c.gpu_error ? fmt::format("{:.2f}", c.gpu_error->psnr) : "n/a";
  return fmt::format("{:.2f} | {} | {} | {} | {}", c.gpu_wall_ms, rmse_text(c.gpu_error), max, psnr,
                     rmse_text(c.cpu_error));
}

}  // namespace

std::vector<TaskSummary> summarize(const std::vector<BenchRow>& rows) {
  std::vector<TaskSummary> out;
  for (const BenchRow& row : rows) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const TaskSummary& s) {
      return s.task == row.task && s.size.width == row.size.width && s.size.height == row.size.height;
    });
    if (!seen) out.push_back(summarize_one(rows, row.task, row.size));
  }
  return out;
}

std::string summary_table(const std::vector<TaskSummary>& summaries) {
  std::string t =
      "| task | size | cheapest under 1/255 RMSE (grid xMSAA) | its GPU ms | its RMSE | 80x40 x1 GPU ms | "
      "80x40 x1 RMSE | max | PSNR | CPU raster 80x40 RMSE |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TaskSummary& s : summaries)
    t += fmt::format("| {} | {} | {} | {} |\n", s.task, size_label(s.size), cheapest_cells(s), course_cells(s));
  return t;
}

std::string sweep_table(const std::vector<BenchRow>& rows, const ImageSize& size) {
  std::vector<std::pair<std::string, int>> points;  // (grid, msaa) in sweep order
  for (const BenchRow& row : rows) {
    const auto key = std::make_pair(grid_label(row.grid), row.msaa);
    if (row.size.width == size.width && row.size.height == size.height &&
        std::find(points.begin(), points.end(), key) == points.end())
      points.push_back(key);
  }
  std::string t = "| grid | MSAA | GPU wall ms | GPU timer ms | CPU raster ms | GPU RMSE | CPU raster RMSE |\n"
                  "|---|---|---|---|---|---|---|\n";
  for (const auto& [grid, msaa] : points) {
    std::vector<double> wall, cpu, gpu_rmse, cpu_rmse;
    std::vector<std::optional<double>> timer;
    bool all_errors = true;
    for (const BenchRow& row : rows) {
      if (row.size.width != size.width || row.size.height != size.height || grid_label(row.grid) != grid ||
          row.msaa != msaa)
        continue;
      wall.push_back(row.gpu_wall_ms);
      cpu.push_back(row.cpu_ms);
      timer.push_back(row.gpu_timer_ms);
      all_errors = all_errors && row.gpu_error && row.cpu_error;
      if (row.gpu_error) gpu_rmse.push_back(row.gpu_error->rmse);
      if (row.cpu_error) cpu_rmse.push_back(row.cpu_error->rmse);
    }
    const auto timer_median = median(timer);
    t += fmt::format("| {} | {} | {:.2f} | {} | {:.2f} | {} | {} |\n", grid, msaa, median(wall),
                     timer_median ? fmt::format("{:.2f}", *timer_median) : "n/a", median(cpu),
                     all_errors ? fmt::format("{:.5f}", median(gpu_rmse)) : "n/a",
                     all_errors ? fmt::format("{:.5f}", median(cpu_rmse)) : "n/a");
  }
  return t;
}

}  // namespace sheen

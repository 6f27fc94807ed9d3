#pragma once
// The answers of `sheen bench` per task and size: the cheapest grid x MSAA
// (by GPU wall time) whose GPU RMSE against the exact reference stays under
// 1/255, and what the course's 80 x 40 grid at 1 sample costs in error.
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_row.h"

namespace sheen {

struct TaskSummary {
  std::string task;
  ImageSize size;
  std::optional<BenchRow> cheapest;  // empty: no point under budget (or no errors)
  std::optional<BenchRow> course;    // 80x40, MSAA 1, if swept
};

std::vector<TaskSummary> summarize(const std::vector<BenchRow>& rows);

// A Markdown table (one line per task and size), n/a where there is no value.
std::string summary_table(const std::vector<TaskSummary>& summaries);

// Per size, grid x MSAA: the median over tasks of GPU wall ms and of GPU RMSE.
std::string sweep_table(const std::vector<BenchRow>& rows, const ImageSize& size);

}  // namespace sheen

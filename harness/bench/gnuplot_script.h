#pragma once
// The plot of `sheen bench`: for one image size, one panel per task of GPU
// RMSE against the exact reference (log scale) over GPU wall time, points
// coloured by MSAA and labelled by grid, the Pareto front as a line and the
// 1/255 budget as a dashed line. The script reads the points from bench.csv;
// the fronts (computed here, bench/pareto.h) are inline data blocks.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_row.h"
#include "bench/pareto.h"

namespace sheen {

struct PlotPanel {
  std::string task;
  std::vector<CostError> front;  // by increasing cost
};

struct PlotRequest {
  std::string csv = "bench.csv";  // as the script opens it (relative to gnuplot's cwd)
  std::string png;                // output file, same
  std::string terminal = "pngcairo";  // or "png" (libgd) where there is no cairo
  ImageSize size;
  std::vector<int> msaa;
  std::vector<PlotPanel> panels;
};

// The panels of one size from the rows: tasks in first-seen order, each with
// the Pareto front of its rows that have a GPU error.
std::vector<PlotPanel> plot_panels(const std::vector<BenchRow>& rows, const ImageSize& size);

std::string gnuplot_script(const PlotRequest& request);

}  // namespace sheen

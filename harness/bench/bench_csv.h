#pragma once
// bench.csv: one row per sweep point (docs/benchmarks.md, "sheen bench").
// Missing values are "n/a"; the CPU raster columns are the 1-sample raster
// reference for every msaa (cpu_msaa is always 1: it has no MSAA).
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_row.h"

namespace sheen {

std::string bench_csv_header();
std::string bench_csv_line(const BenchRow& row);
// Header + one line per row, through write_file_atomic.
void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows);

// Column numbers (1-based, as gnuplot counts) of the CSV, for the plot script.
inline constexpr int kCsvTaskColumn = 1;
inline constexpr int kCsvWidthColumn = 2;
inline constexpr int kCsvGridColumn = 4;
inline constexpr int kCsvMsaaColumn = 5;
inline constexpr int kCsvGpuWallColumn = 6;
inline constexpr int kCsvGpuRmseColumn = 11;

}  // namespace sheen

#pragma once
// What `sheen bench` leaves in --out: bench.csv, bench_WxH.gp + .png (one per
// size), summary.md (the answers and the per-size sweep tables).
#include <filesystem>
#include <string>

#include "bench/bench_run.h"
#include "bench/sweep.h"

namespace sheen {

struct BenchReport {
  std::string summary_markdown;  // also written to summary.md
  std::string plot_message;      // bench/bench_plots.h's line
};

// header: a line or two put first in summary.md (date, machine, driver).
BenchReport write_bench_report(const SweepResult& result, const SweepSpec& spec, const std::filesystem::path& out_dir,
                               const std::string& header, const std::string& gnuplot = "gnuplot");

}  // namespace sheen

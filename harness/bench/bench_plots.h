#pragma once
// Runs gnuplot on the scripts of bench/gnuplot_script.h: one script and one
// PNG per image size, in the --out folder. gnuplot is a child process; a
// missing gnuplot leaves the scripts and is said, not fatal.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_row.h"

namespace sheen {

struct PlotOutcome {
  std::vector<std::filesystem::path> scripts;  // always written
  std::vector<std::filesystem::path> images;   // the PNGs gnuplot made
  std::string message;                         // one line: what was plotted or why not
};

// gnuplot: a program name looked up in PATH, or a path.
PlotOutcome write_plots(const std::vector<BenchRow>& rows, const std::vector<ImageSize>& sizes,
                        const std::filesystem::path& out_dir, const std::string& gnuplot = "gnuplot");

}  // namespace sheen

#include "bench/bench_plots.h"

#include <fmt/format.h>

#include <algorithm>

#include "bench/gnuplot_run.h"
#include "bench/gnuplot_script.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

bool has_errors(const std::vector<BenchRow>& rows) {
  for (const BenchRow& row : rows)
    if (row.gpu_error) return true;
  return false;
}

}  // namespace

PlotOutcome write_plots(const std::vector<BenchRow>& rows, const std::vector<ImageSize>& sizes,
                        const fs::path& out_dir, const std::string& gnuplot) {
  PlotOutcome outcome;
  const std::optional<fs::path> found = find_gnuplot(gnuplot);
  const bool have_gnuplot = found.has_value();
  const fs::path program = found.value_or(fs::path());
  std::vector<std::string> pngs;
  for (const ImageSize& size : sizes) {
    PlotRequest request;
    request.png = "bench_" + size_label(size) + ".png";
    request.terminal = have_gnuplot ? gnuplot_png_terminal(program) : "pngcairo";
    request.size = size;
    for (const BenchRow& row : rows)
      if (std::find(request.msaa.begin(), request.msaa.end(), row.msaa) == request.msaa.end())
        request.msaa.push_back(row.msaa);
    request.panels = plot_panels(rows, size);
    const fs::path script = out_dir / ("bench_" + size_label(size) + ".gp");
    write_text_file(script, gnuplot_script(request));
    outcome.scripts.push_back(script);
    pngs.push_back(request.png);
  }
  if (!has_errors(rows)) {
    outcome.message = "plots skipped: no errors against the exact reference (n/a); gnuplot scripts written";
    return outcome;
  }
  if (!have_gnuplot) {
    outcome.message = fmt::format("plots skipped: {} not found (install gnuplot-nox); gnuplot scripts written", gnuplot);
    return outcome;
  }
  for (std::size_t i = 0; i < outcome.scripts.size(); ++i) {
    const fs::path png = out_dir / pngs[i];
    if (!run_gnuplot(program, outcome.scripts[i], png)) {
      outcome.message = fmt::format("plots failed: gnuplot {} exited non-zero", outcome.scripts[i].string());
      return outcome;
    }
    outcome.images.push_back(png);
  }
  outcome.message = fmt::format("{} plot(s) written by {}", outcome.images.size(), program.string());
  return outcome;
}

}  // namespace sheen

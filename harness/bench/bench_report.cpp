#include "bench/bench_report.h"

#include <fmt/format.h>

#include "bench/bench_csv.h"
#include "bench/bench_plots.h"
#include "bench/bench_summary.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

std::string summary_markdown(const SweepResult& result, const SweepSpec& spec, const std::string& header) {
  std::string md = "# sheen bench\n\n" + header + "\n\n";
  if (!result.exact_status.empty())
    md += fmt::format("Errors are n/a: the exact reference failed: {}\n\n", result.exact_status);
  if (!result.skipped_msaa.empty()) md += result.skipped_msaa + "\n\n";
  md += fmt::format("{} runs per point (median), exact reference {}x{} samples per pixel. CPU raster columns are "
                    "the 1-sample raster reference for every MSAA count (it has no MSAA).\n\n",
                    spec.runs, spec.exact_samples, spec.exact_samples);
  md += "## Per task\n\n" + summary_table(summarize(result.rows)) + "\n";
  for (const ImageSize& size : spec.sizes)
    md += fmt::format("## {} (medians over the tasks)\n\n{}\n", size_label(size), sweep_table(result.rows, size));
  return md;
}

}  // namespace

BenchReport write_bench_report(const SweepResult& result, const SweepSpec& spec, const fs::path& out_dir,
                               const std::string& header, const std::string& gnuplot) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(ExitCode::output, fmt::format("{}: cannot create directory: {}", out_dir.string(), ec.message()));
  write_bench_csv(out_dir / "bench.csv", result.rows);
  BenchReport report;
  report.plot_message = write_plots(result.rows, spec.sizes, out_dir, gnuplot).message;
  report.summary_markdown = summary_markdown(result, spec, header);
  write_text_file(out_dir / "summary.md", report.summary_markdown);
  return report;
}

}  // namespace sheen

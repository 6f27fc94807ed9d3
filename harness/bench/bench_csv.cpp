#include "bench/bench_csv.h"

#include <fmt/format.h>

#include <cmath>

#include "util/atomic_file.h"

namespace sheen {

namespace {

// Shortest text that reads back as the same double ("%.17g" would be noise).
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : "n/a"; }

std::string error_columns(const std::optional<ErrorStats>& e) {
  if (!e) return "n/a,n/a,n/a";
  return fmt::format("{},{},{}", number(e->max), number(e->rmse), number(e->psnr));
}

}  // namespace

std::string bench_csv_header() {
  return "task,width,height,grid,msaa,gpu_wall_ms,gpu_timer_ms,cpu_ms,cpu_msaa,"
         "gpu_max,gpu_rmse,gpu_psnr,cpu_max,cpu_rmse,cpu_psnr";
}

std::string bench_csv_line(const BenchRow& r) {
  return fmt::format("{},{},{},{},{},{},{},{},1,{},{}", r.task, r.size.width, r.size.height, grid_label(r.grid),
                     r.msaa, number(r.gpu_wall_ms), optional_number(r.gpu_timer_ms), number(r.cpu_ms),
                     error_columns(r.gpu_error), error_columns(r.cpu_error));
}

void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows) {
  std::string text = bench_csv_header() + "\n";
  for (const BenchRow& row : rows) text += bench_csv_line(row) + "\n";
  write_text_file(file, text);
}

}  // namespace sheen

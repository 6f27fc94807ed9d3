#include "bench/bench_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "bench/gnuplot_script.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool find_program(const std::string& name, fs::path& found) {
  if (name.find('/') != std::string::npos) {
    found = name;
    return fs::exists(found);
  }
  std::istringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  std::string dir;
  while (std::getline(path, dir, ':')) {
    std::error_code ec;
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (fs::is_regular_file(candidate, ec)) {
      found = candidate;
      return true;
    }
  }
  return false;
}

int run_quietly(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

// pngcairo where this gnuplot has it (anti-aliased), else libgd's png.
std::string png_terminal(const fs::path& gnuplot) {
  const std::string probe = shell_quoted(gnuplot.string()) + " -e " + shell_quoted("set terminal pngcairo");
  return run_quietly(probe) == 0 ? "pngcairo" : "png";
}

// The script reads bench.csv relative to its folder; its PNG goes to a
// temporary file that write_file_atomic renames.
bool run_gnuplot(const fs::path& program, const fs::path& script, const fs::path& png) {
  try {
    write_file_atomic(png, [&](const fs::path& tmp) {
      const std::string set_output = "outfile='" + fs::absolute(tmp).string() + "'";
      const std::string command = fmt::format("cd {} && {} -e {} {}", shell_quoted(script.parent_path().string()),
                                              shell_quoted(program.string()), shell_quoted(set_output),
                                              shell_quoted(script.filename().string()));
      if (run_quietly(command) != 0 || !fs::exists(tmp))
        throw Error(ExitCode::output, fmt::format("{}: gnuplot failed", script.string()));
    });
  } catch (const Error&) {
    return false;
  }
  return true;
}

bool has_errors(const std::vector<BenchRow>& rows) {
  for (const BenchRow& row : rows)
    if (row.gpu_error) return true;
  return false;
}

}  // namespace

PlotOutcome write_plots(const std::vector<BenchRow>& rows, const std::vector<ImageSize>& sizes,
                        const fs::path& out_dir, const std::string& gnuplot) {
  PlotOutcome outcome;
  fs::path program;
  const bool have_gnuplot = find_program(gnuplot, program);
  std::vector<std::string> pngs;
  for (const ImageSize& size : sizes) {
    PlotRequest request;
    request.png = "bench_" + size_label(size) + ".png";
    request.terminal = have_gnuplot ? png_terminal(program) : "pngcairo";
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

#include "bench/gnuplot_run.h"

#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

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

int run_quietly(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

}  // namespace

std::string gnuplot_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::optional<fs::path> find_gnuplot(const std::string& name) {
  if (name.find('/') != std::string::npos) return fs::exists(name) ? std::optional<fs::path>(name) : std::nullopt;
  std::istringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  std::string dir;
  while (std::getline(path, dir, ':')) {
    std::error_code ec;
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::string gnuplot_png_terminal(const fs::path& program) {
  const std::string probe = shell_quoted(program.string()) + " -e " + shell_quoted("set terminal pngcairo");
  return run_quietly(probe) == 0 ? "pngcairo" : "png";
}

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

}  // namespace sheen

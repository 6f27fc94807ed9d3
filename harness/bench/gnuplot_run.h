#pragma once
// What every gnuplot script of sheen shares (sheen bench's plots, sheen
// mutate's): quoting strings for gnuplot, finding gnuplot, and running a
// script whose PNG is written atomically. gnuplot is a child process; a
// missing gnuplot is said by the callers, not fatal.
#include <filesystem>
#include <optional>
#include <string>

namespace sheen {

// gnuplot's single-quoted string: no escapes except '' for '.
std::string gnuplot_quoted(const std::string& text);
// A program name looked up in PATH, or a path; nullopt if not there.
std::optional<std::filesystem::path> find_gnuplot(const std::string& name);
// pngcairo where this gnuplot has it (anti-aliased), else libgd's png.
std::string gnuplot_png_terminal(const std::filesystem::path& program);
// Runs the script from its folder (it reads its CSV relative to it) with
// outfile set to a temporary file that becomes `png`; false on failure.
bool run_gnuplot(const std::filesystem::path& program, const std::filesystem::path& script,
                 const std::filesystem::path& png);

}  // namespace sheen

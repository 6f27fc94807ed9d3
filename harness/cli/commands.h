#pragma once
// Each `sheen` subcommand adds itself to the CLI11 app. Its callback runs the
// command and stores the process exit code (README.md, "Exit codes") in
// exit_code; errors are sheen::Error, caught and printed in main.cpp.
#include <CLI/CLI.hpp>

namespace sheen::cli {

void add_render_command(CLI::App& app, int& exit_code);
void add_assets_command(CLI::App& app, int& exit_code);
void add_diff_command(CLI::App& app, int& exit_code);
void add_golden_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_grade_command(CLI::App& app, int& exit_code);
void add_autograder_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_stress_command(CLI::App& app, int& exit_code);
void add_mutate_command(CLI::App& app, int& exit_code);

}  // namespace sheen::cli

// sheen: headless GLSL shader regression harness and grader.
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "util/error.h"
#include "util/malloc_policy.h"

namespace {

struct Subcommand {
  const char* name;
  void (*add)(CLI::App& app, int& exit_code);
};

// In the order `sheen --help` lists them.
constexpr std::array<Subcommand, 10> kSubcommands{{
    {"render", sheen::cli::add_render_command},
    {"assets", sheen::cli::add_assets_command},
    {"diff", sheen::cli::add_diff_command},
    {"golden", sheen::cli::add_golden_command},
    {"check", sheen::cli::add_check_command},
    {"grade", sheen::cli::add_grade_command},
    {"autograder", sheen::cli::add_autograder_command},
    {"bench", sheen::cli::add_bench_command},
    {"stress", sheen::cli::add_stress_command},
    {"mutate", sheen::cli::add_mutate_command},
}};

// Only the parser that this command line uses is built: the subcommand named
// by the first argument (the app has no options of its own but --help and
// --version), none for --version, every one otherwise (--help, no
// subcommand, a misspelt one), so that help and errors list them all.
// Building every parser was most of sheen's own start-up
// (docs/benchmarks.md, "Start-up").
void add_subcommands(CLI::App& app, int argc, char** argv, int& exit_code) {
  const char* first = argc > 1 ? argv[1] : "";
  if (std::strcmp(first, "--version") == 0) return;
  for (const Subcommand& sub : kSubcommands) {
    if (std::strcmp(first, sub.name) == 0) return sub.add(app, exit_code);
  }
  for (const Subcommand& sub : kSubcommands) sub.add(app, exit_code);
}

}  // namespace

int main(int argc, char** argv) {
  sheen::keep_freed_heap_for_reuse();
  CLI::App app{"sheen: render the course's GLSL shaders headless, check them against a CPU reference"};
  app.set_version_flag("--version", std::string("sheen ") + SHEEN_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  add_subcommands(app, argc, argv, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(sheen::ExitCode::usage);
  } catch (const sheen::Error& e) {
    std::fprintf(stderr, "sheen: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system refuses where sheen looks it up (a name too long, a
    // loop of links, a folder it may not search): writes report their own
    // errors (exit 7), so what is left is a path given as input.
    std::fprintf(stderr, "sheen: %s: %s\n", e.path1().c_str(), e.code().message().c_str());
    return static_cast<int>(sheen::ExitCode::input);
  } catch (const std::bad_alloc&) {
    // Every input is checked against its limit first (util/input_limits.h),
    // so this is a memory limit (ulimit -v, a cgroup) below what they need.
    std::fputs("sheen: out of memory (a memory limit below what these inputs need; docs/reliability.md)\n", stderr);
    return static_cast<int>(sheen::ExitCode::out_of_memory);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sheen: internal error: %s\n", e.what());
    return 70;
  }
  return exit_code;
}

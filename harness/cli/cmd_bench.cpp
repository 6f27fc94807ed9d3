// sheen bench: sweep grid, MSAA and size against the exact reference (placeholder until it lands).
#include "cli/commands.h"
#include "util/error.h"

namespace sheen::cli {

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("bench", "sweep grid, MSAA and size against the exact reference (not implemented yet)");
  cmd->callback([&exit_code] {
    exit_code = 0;
    throw Error(ExitCode::usage, "sheen bench: not implemented yet");
  });
}

}  // namespace sheen::cli

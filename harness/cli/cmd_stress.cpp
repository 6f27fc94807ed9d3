// sheen stress: extreme scenes on the GPU and both references (placeholder until it lands).
#include "cli/commands.h"
#include "util/error.h"

namespace sheen::cli {

void add_stress_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("stress", "extreme scenes on the GPU and both references (not implemented yet)");
  cmd->callback([&exit_code] {
    exit_code = 0;
    throw Error(ExitCode::usage, "sheen stress: not implemented yet");
  });
}

}  // namespace sheen::cli

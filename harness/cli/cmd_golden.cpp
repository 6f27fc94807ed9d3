// sheen golden [SCENE|DIR ...] : make, compare, update or verify the golden
// images (CPU reference renders) that `sheen check` judges the GPU against.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "golden/golden_command.h"

namespace sheen::cli {

void add_golden_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GoldenOptions>();
  CLI::App* cmd = app.add_subcommand(
      "golden", "Render scenes with the CPU reference into golden/ (new goldens are written; changes need --update)");
  cmd->add_option("scenes", options->scenes, "Scene files or folders (default: every scene under --scenes-root)");
  auto* update = cmd->add_flag("--update", options->update, "Replace goldens that would change");
  cmd->add_flag("--verify", options->verify,
                "Write nothing; exit 1 unless every golden is bit-identical to a fresh render and its sidecar matches")
      ->excludes(update);
  cmd->add_option("--golden", options->roots.golden, "Golden folder")->capture_default_str();
  cmd->add_option("--scenes-root", options->roots.scenes, "Scenes folder that golden/ mirrors")
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = run_golden(*options, std::cout); });
}

}  // namespace sheen::cli

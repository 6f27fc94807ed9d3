// sheen autograder --out DIR: Gradescope's autograder bundle
// (report/autograder_bundle.h; docs/deploy.md, "Gradescope").
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "report/autograder_bundle.h"
#include "util/data_dir.h"

namespace sheen::cli {

void add_autograder_command(CLI::App& app, int& exit_code) {
  auto out = std::make_shared<std::string>();
  // A build tree's data folder is its source tree (util/data_dir.h); an
  // installed sheen has no sources, so --source names a checkout.
  auto source = std::make_shared<std::string>(data_path(".").lexically_normal().string());
  CLI::App* cmd = app.add_subcommand(
      "autograder", "Write Gradescope's autograder bundle (setup.sh, run_autograder, the source tree to build)");
  cmd->add_option("--out", *out, "The bundle's folder (new or empty); zip its contents for Gradescope")->required();
  cmd->add_option("--source", *source, "sheen's source tree to bundle")->capture_default_str();
  cmd->callback([out, source, &exit_code] {
    write_autograder_bundle(*out, *source);
    std::cout << "autograder bundle in " << *out << "; for Gradescope: (cd " << *out
              << " && zip -qr ../autograder.zip .)\n";
    exit_code = 0;
  });
}

}  // namespace sheen::cli

// `sheen assets --out DIR [--list]`: export or list the built-in assets.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "assets/asset_export.h"
#include "assets/procedural.h"
#include "cli/commands.h"
#include "util/error.h"

namespace sheen::cli {
namespace {

struct AssetsOptions {
  std::string out_dir;
  bool list = false;
};

std::string size_of(const BuiltinAsset& asset) {
  if (asset.kind == AssetKind::cube_map) {
    const int n = make_builtin_cube_map(asset.name)[0].width;
    return fmt::format("6x{}x{}", n, n);
  }
  const Image8 image =
      asset.kind == AssetKind::decal ? make_builtin_decal(asset.name) : make_builtin_height_map(asset.name);
  return fmt::format("{}x{}", image.width, image.height);
}

void list_assets() {
  for (const BuiltinAsset& asset : builtin_assets()) {
    fmt::print("{:<14} {:<10} {:<9} {}\n", asset.name, asset.kind_name, size_of(asset), asset.description);
  }
}

void run_assets(const AssetsOptions& options) {
  if (options.out_dir.empty() && !options.list) {
    throw Error(ExitCode::usage, "assets: pass --out DIR to export the built-ins, or --list");
  }
  if (options.list) list_assets();
  if (!options.out_dir.empty()) export_builtin_assets(options.out_dir);
}

}  // namespace

void add_assets_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<AssetsOptions>();
  CLI::App* cmd = app.add_subcommand("assets", "Export the built-in procedural textures as PNG, or list them");
  cmd->add_option("--out", options->out_dir, "Folder to write NAME_decal.png, NAME_height.png, NAME_xpos.png ...");
  cmd->add_flag("--list", options->list, "Print each built-in's name, kind, size and description");
  cmd->callback([options, &exit_code] {
    run_assets(*options);
    exit_code = static_cast<int>(ExitCode::ok);
  });
}

}  // namespace sheen::cli

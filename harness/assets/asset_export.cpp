#include "assets/asset_export.h"

#include <string>
#include <system_error>

#include "assets/course_assets.h"
#include "assets/procedural.h"
#include "image/image_io.h"
#include "util/error.h"

namespace sheen {
namespace {

void export_one(const std::filesystem::path& dir, const BuiltinAsset& asset) {
  const std::string name(asset.name);
  switch (asset.kind) {
    case AssetKind::decal:
      write_png(dir / (name + "_decal.png"), make_builtin_decal(name));
      break;
    case AssetKind::height_map:
      write_png(dir / (name + "_height.png"), make_builtin_height_map(name));
      break;
    case AssetKind::cube_map: {
      const CubeFaces faces = make_builtin_cube_map(name);
      for (int i = 0; i < 6; ++i) write_png(dir / (name + "_" + kCubeFaceNames[i] + ".png"), faces[i]);
      break;
    }
  }
}

}  // namespace

void export_builtin_assets(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(ExitCode::output, out_dir.string() + ": cannot create folder: " + ec.message());
  for (const BuiltinAsset& asset : builtin_assets()) export_one(out_dir, asset);
}

}  // namespace sheen

#pragma once
// Resolves the scene's texture references to images and their mip chains,
// and caches them by content so that many scenes in one process share them.
//
// A reference is, in this order:
//  1. with --assets DIR, a course asset name ("Texas Longhorn", "Outward
//     bumps", "Cloudy hills", ...): the course's file, DIR/tga/FILE or
//     DIR/FILE (missing: an error naming both, no silent stand-in);
//  2. a built-in procedural asset name (assets/procedural.h), e.g. "emblem",
//     "outward_bumps", "cloudy_hills", or a course name with a built-in
//     stand-in ("Texas Longhorn" -> emblem); names are case-insensitive and
//     ' ', '-' and '_' are the same;
//  3. a file path (absolute, or relative to the scene file's folder, then to
//     --assets DIR). For a cube map, the path is the common prefix NAME of
//     NAME_xpos.tga ... NAME_zneg.tga (any of .tga .png .jpg), or a folder
//     holding xpos.* ... zneg.*.
// Anything else: Error(ExitCode::input) naming the reference and what was tried.
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "assets/texture_data.h"

namespace sheen {

struct AssetOptions {
  std::optional<std::filesystem::path> assets_dir;  // --assets DIR
  // Where built-in cube maps are kept between processes (assets/
  // builtin_cube_cache.h; `sheen grade` uses its variant cache); none: each
  // process generates them.
  std::optional<std::filesystem::path> builtin_cache_dir;
};

class AssetLibrary {
 public:
  explicit AssetLibrary(AssetOptions options = {});

  // `base_dir` is the scene file's folder (for relative paths).
  const Image8& decal(const std::string& ref, const std::filesystem::path& base_dir = {});       // RGBA8
  const Image8& height_map(const std::string& ref, const std::filesystem::path& base_dir = {});  // 1 channel
  const CubeFaces& cube_map(const std::string& ref, const std::filesystem::path& base_dir = {});  // RGBA8 faces

  const MipChain& decal_mips(const std::string& ref, const std::filesystem::path& base_dir = {});
  const MipChain& normal_map_mips(const std::string& ref, double bump_scale,
                                  const std::filesystem::path& base_dir = {});  // RGB8
  const CubeMips& cube_mips(const std::string& ref, const std::filesystem::path& base_dir = {});

  // How many images were built or loaded (tests check resource skipping).
  int builds() const { return builds_; }

 private:
  AssetOptions options_;
  std::mutex mutex_;
  int builds_ = 0;
  std::map<std::string, Image8> images_;
  std::map<std::string, CubeFaces> cubes_;
  std::map<std::string, MipChain> mips_;
  std::map<std::string, CubeMips> cube_mips_;
};

}  // namespace sheen

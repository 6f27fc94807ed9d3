#pragma once
// Built-in procedural assets: deterministic stand-ins for the course's images
// (no clock, no global RNG state; the same build gives the same bytes).
// docs/textures.md describes each one and the course name it replaces.
#include <span>
#include <string>
#include <string_view>

#include "assets/texture_data.h"

namespace sheen {

enum class AssetKind { decal, height_map, cube_map };

struct BuiltinAsset {
  std::string_view name;       // normalised: lower case, '_' between words
  std::string_view kind_name;  // "decal", "height_map", "cube_map"
  AssetKind kind;
  std::string_view description;
};

// Every built-in, decals first, then height maps, then cube maps.
std::span<const BuiltinAsset> builtin_assets();

// The built-in of that kind named `name` (any spelling normalize_asset_name
// accepts), or nullptr.
const BuiltinAsset* find_builtin_asset(AssetKind kind, std::string_view name);

// Each throws Error(ExitCode::input) for a name that is not a built-in of
// its kind.
Image8 make_builtin_decal(std::string_view name);        // RGBA8
Image8 make_builtin_height_map(std::string_view name);   // 1 channel
CubeFaces make_builtin_cube_map(std::string_view name);  // six RGBA8 faces, square

// Lower case; ' ' and '-' become '_' ("Outward bumps" -> "outward_bumps").
std::string normalize_asset_name(std::string_view name);

}  // namespace sheen

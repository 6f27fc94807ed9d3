#include "assets/procedural.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "assets/cube_map_faces.h"
#include "assets/procedural_builders.h"
#include "util/error.h"

namespace sheen {
namespace {

struct Entry {
  BuiltinAsset asset;
  Image8 (*image)() = nullptr;     // decals and height maps
  CubeFaces (*cube)() = nullptr;   // cube maps
};

constexpr AssetKind kDecal = AssetKind::decal;
constexpr AssetKind kHeight = AssetKind::height_map;
constexpr AssetKind kCube = AssetKind::cube_map;

// The one table of built-ins (docs/textures.md lists the same).
const Entry kEntries[] = {
    {{"emblem", "decal", kDecal,
      "burnt-orange steer head with a white 'F' on white; stands in for Texas Longhorn"},
     builtin::emblem},
    {{"solid_white", "decal", kDecal, "plain white"},
     [] { return builtin::solid({1.0, 1.0, 1.0}, 64); }},
    {{"solid_green", "decal", kDecal, "plain green (0,255,0)"},
     [] { return builtin::solid({0.0, 1.0, 0.0}, 64); }},
    {{"brick", "decal", kDecal, "red bricks (NPOT size) in grey mortar, 4 x 8 courses"},
     builtin::brick_decal},
    {{"green_stripes", "decal", kDecal, "vertical green and pale stripes, 16 texels wide"},
     builtin::green_stripes},
    {{"outward_bumps", "height_map", kHeight, "round domes on an 8 x 8 grid"},
     builtin::outward_bumps},
    {{"inward_bumps", "height_map", kHeight, "dimples: 255 - outward_bumps"},
     builtin::inward_bumps},
    {{"brick", "height_map", kHeight, "bricks raised between mortar grooves (matches the brick decal)"},
     builtin::brick_height},
    {{"stripes", "height_map", kHeight, "flat-topped ridges, 8 across"},
     builtin::stripes_height},
    {{"mosaic", "height_map", kHeight, "irregular tiles between grooves"},
     builtin::mosaic_height},
    {{"cloudy_hills", "cube_map", kCube,
      "blue sky, perlin clouds, green hills on the horizon, fields below"},
     nullptr, builtin::cloudy_hills},
    {{"foggy_desert", "cube_map", kCube, "pale hazy sky over sandy dunes"},
     nullptr, builtin::foggy_desert},
    {{"debug_cube", "cube_map", kCube,
      "six flat colours labelled +X -X +Y -Y +Z -Z, upright from inside"},
     nullptr, builtin::debug_cube},
};

const Entry* find_entry(AssetKind kind, std::string_view name) {
  const std::string key = normalize_asset_name(name);
  for (const Entry& e : kEntries) {
    if (e.asset.kind == kind && e.asset.name == key) return &e;
  }
  return nullptr;
}

const Entry& require_entry(AssetKind kind, std::string_view name, std::string_view what) {
  const Entry* e = find_entry(kind, name);
  if (!e) {
    throw Error(ExitCode::input,
                "asset '" + std::string(name) + "' is not a built-in " + std::string(what));
  }
  return *e;
}

}  // namespace

std::span<const BuiltinAsset> builtin_assets() {
  static const std::vector<BuiltinAsset> assets = [] {
    std::vector<BuiltinAsset> v;
    for (const Entry& e : kEntries) v.push_back(e.asset);
    return v;
  }();
  return assets;
}

const BuiltinAsset* find_builtin_asset(AssetKind kind, std::string_view name) {
  const Entry* e = find_entry(kind, name);
  return e ? &e->asset : nullptr;
}

Image8 make_builtin_decal(std::string_view name) {
  return require_entry(kDecal, name, "decal").image();
}

Image8 make_builtin_height_map(std::string_view name) {
  return require_entry(kHeight, name, "height map").image();
}

CubeFaces make_builtin_cube_map(std::string_view name) {
  return require_entry(kCube, name, "cube map").cube();
}

std::string normalize_asset_name(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    if (c == ' ' || c == '-') c = '_';
    else if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

namespace builtin {

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::floor(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5));
}

double hash01(std::uint32_t a, std::uint32_t b) {
  // splitmix64's finaliser over the pair: no state, same value everywhere.
  std::uint64_t z = (static_cast<std::uint64_t>(a) << 32 | b) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

Image8 render_image(int width, int height, int channels,
                    const std::function<glm::dvec3(int x, int y)>& colour) {
  Image8 image(width, height, channels, 255);
  const int colour_channels = std::min(channels, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 c = colour(x, y);
      for (int k = 0; k < colour_channels; ++k) image.at(x, y, k) = to_byte(c[k]);
    }
  }
  return image;
}

CubeFaces render_cube_faces(int size, const std::function<glm::dvec3(const glm::dvec3& d)>& colour) {
  CubeFaces faces;
  for (int face = 0; face < 6; ++face) {
    faces[face] = render_image(size, size, 4, [&](int i, int j) {
      return colour(glm::normalize(cube_face_direction(face, (i + 0.5) / size, (j + 0.5) / size)));
    });
  }
  return faces;
}

}  // namespace builtin
}  // namespace sheen

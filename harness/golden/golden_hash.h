#pragma once
// Content hashes recorded in golden sidecars: FNV-1a 64 (the same function as
// image_buf.h's content_hash), written as 16 lowercase hex digits.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "assets/asset_library.h"
#include "scene/scene.h"

namespace sheen {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffset);
std::string hash_hex(std::uint64_t hash);

// The hash of a file's bytes; Error(input) naming the file if unreadable.
std::string file_hash(const std::filesystem::path& file);

// Which textures a scene's pictures depend on. The rule goes by the fragment
// shader's NN_ prefix (original-harness.md, "Files a student submits"): the
// decal for 01 and 06, the normal map for 03, 06, 08 and 09, the cube map for
// 07, 08, 09 and whenever the backdrop is drawn. A shader without a known
// prefix is taken to use all three.
struct TextureUse {
  bool decal = false;
  bool normal_map = false;
  bool cube_map = false;
};
TextureUse texture_use(const Scene& scene);

// Combined hash of every mip level of the textures texture_use() names, as
// the CPU reference samples them (the same AssetLibrary entries).
std::string assets_hash(const Scene& scene, AssetLibrary& assets);

}  // namespace sheen

#include "golden/golden_hash.h"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <set>

#include "util/error.h"

namespace sheen {
namespace {

constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t add_u64(std::uint64_t hash, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) {
    hash ^= (value >> (8 * i)) & 0xffu;
    hash *= kFnvPrime;
  }
  return hash;
}

std::uint64_t add_chain(std::uint64_t hash, std::string_view label, const MipChain& chain) {
  hash = fnv1a64(label, hash);
  for (const Image8& level : chain.levels) hash = add_u64(hash, content_hash(level));
  return hash;
}

// -1 when the name has no two-digit "NN_" prefix.
int shader_number(const std::string& fragment_shader) {
  const std::string name = std::filesystem::path(fragment_shader).filename().string();
  if (name.size() < 3 || name[2] != '_' || !std::isdigit(static_cast<unsigned char>(name[0])) ||
      !std::isdigit(static_cast<unsigned char>(name[1])))
    return -1;
  return (name[0] - '0') * 10 + (name[1] - '0');
}

bool in(int n, std::set<int> set) { return set.count(n) > 0; }

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

std::string hash_hex(std::uint64_t hash) { return fmt::format("{:016x}", hash); }

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ExitCode::input, file.string() + ": cannot read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return hash_hex(fnv1a64(bytes));
}

TextureUse texture_use(const Scene& scene) {
  const int n = shader_number(scene.fragment_shader);
  if (n < 0 || n > 9) return {true, true, true};
  return {in(n, {1, 6}), in(n, {3, 6, 8, 9}), scene.backdrop || in(n, {7, 8, 9})};
}

std::string assets_hash(const Scene& scene, AssetLibrary& assets) {
  const TextureUse use = texture_use(scene);
  const std::filesystem::path base = scene.file.parent_path();
  std::uint64_t hash = kFnvOffset;
  if (use.decal) hash = add_chain(hash, "decal", assets.decal_mips(scene.decal, base));
  if (use.normal_map)
    hash = add_chain(hash, "normal_map", assets.normal_map_mips(scene.height_map, scene.bump_scale, base));
  if (use.cube_map) {
    const CubeMips& faces = assets.cube_mips(scene.environment, base);
    for (const MipChain& face : faces) hash = add_chain(hash, "cube_face", face);
  }
  return hash_hex(hash);
}

}  // namespace sheen

#include "grade/variant_cache.h"

#include <fstream>
#include <iterator>

#include "cpu/cpu_renderer.h"
#include "cpu/tolerance_envelope.h"
#include "cpu/twins/variant_space.h"
#include "golden/golden_hash.h"
#include "golden/golden_sidecar.h"
#include "golden/golden_store.h"
#include "util/binary_identity.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

GoldenPaths cache_paths(const fs::path& dir, const VariantScene& s, const std::string& name) {
  GoldenPaths p = golden_files(dir, s.scene.name + "/" + hash_hex(fnv1a64(name)), s.scene.format);
  p.scene_file = s.file;
  return p;
}

// Every key of `fresh` holds the same value in `stored`.
bool same_key(const nlohmann::json& stored, const nlohmann::json& fresh) {
  for (const auto& [key, value] : fresh.items())
    if (!stored.contains(key) || stored[key] != value) return false;
  return true;
}

bool hash_matches(const nlohmann::json& sidecar, const char* key, const ImageF& image) {
  return sidecar.contains(key) && sidecar[key] == hash_hex(content_hash(image));
}

}  // namespace

AssetOptions grading_asset_options(const fs::path& dir) {
  AssetOptions options;
  if (!dir.empty()) options.builtin_cache_dir = dir / "builtin-assets";
  return options;
}

VariantCache::VariantCache(fs::path dir, AssetLibrary& assets) : dir_(std::move(dir)), assets_(assets) {}

const VariantCache::SceneKey& VariantCache::scene_key(const VariantScene& s) {
  auto it = scene_keys_.find(s.scene.name);
  if (it == scene_keys_.end())
    it = scene_keys_.emplace(s.scene.name, SceneKey{file_hash(s.file), assets_hash(s.scene, assets_)}).first;
  return it->second;
}

nlohmann::json VariantCache::entry_key(const VariantScene& s, const std::string& name) {
  const SceneKey& k = scene_key(s);
  return {{"scene_hash", k.scene_hash}, {"assets_hash", k.assets_hash}, {"twin_version", kCpuReferenceVersion},
          {"sheen_binary", running_binary_identity()}, {"variant", name}, {"width", s.scene.width},
          {"height", s.scene.height}};
}

bool VariantCache::load(const VariantScene& s, const std::string& name, bool need_envelope, Entry& e) {
  if (dir_.empty()) return false;
  try {
    const StoredGolden g = read_golden(cache_paths(dir_, s, name));
    if (!g.image || !g.sidecar_text) return false;
    const nlohmann::json stored = nlohmann::json::parse(*g.sidecar_text, nullptr, false);
    if (stored.is_discarded() || !same_key(stored, entry_key(s, name)) || !hash_matches(stored, "image_hash", *g.image))
      return false;
    const bool envelope_ok = g.envelope && hash_matches(stored, "envelope_hash", *g.envelope);
    if (need_envelope && !envelope_ok) return false;
    e.image = *g.image;
    if (envelope_ok) e.envelope = *g.envelope;
    ++disk_hits_;
    return true;
  } catch (const Error&) {
    return false;  // unreadable: rendered again and rewritten
  }
}

void VariantCache::store(const VariantScene& s, const std::string& name, const Entry& e) {
  if (dir_.empty()) return;
  const GoldenPaths paths = cache_paths(dir_, s, name);
  const ImageF* envelope = e.envelope.empty() ? nullptr : &e.envelope;
  nlohmann::json sidecar = make_sidecar(paths, s.scene, e.image, scene_key(s).assets_hash, envelope);
  sidecar.update(entry_key(s, name));
  write_golden(paths, e.image, sidecar_text(sidecar), envelope);
}

VariantCache::Entry& VariantCache::entry(const VariantScene& s, const cpu::TwinVariant& variant) {
  const std::string name = cpu::variant_name(variant, s.task);
  Entry& e = entries_[s.scene.name + "\n" + name];
  if (e.image.empty() && !load(s, name, false, e)) {
    CpuRenderOptions options;
    options.variant = variant;
    e.exact = render_cpu(s.scene, assets_, options);
    e.image = stored_form(e.exact, s.scene.format);
    ++renders_;
    store(s, name, e);
  }
  return e;
}

const ImageF& VariantCache::image(const VariantScene& s, const cpu::TwinVariant& variant) {
  return entry(s, variant).image;
}

const ImageF& VariantCache::envelope(const VariantScene& s, const cpu::TwinVariant& variant) {
  Entry& e = entry(s, variant);
  if (!e.envelope.empty()) return e.envelope;
  const std::string name = cpu::variant_name(variant, s.task);
  if (e.exact.empty() && load(s, name, true, e)) return e.envelope;
  CpuRenderOptions options;
  options.variant = variant;
  if (e.exact.empty()) e.exact = render_cpu(s.scene, assets_, options);
  e.envelope = stored_envelope(render_tolerance_envelope(s.scene, assets_, e.exact, options));
  renders_ += 3;
  store(s, name, e);
  return e.envelope;
}

}  // namespace sheen

#include "golden/golden_sidecar.h"

#include <algorithm>
#include <set>

#include "cpu/cpu_renderer.h"
#include "golden/golden_hash.h"

namespace sheen {

ImageStats image_stats(const ImageF& image) {
  ImageStats s;
  s.min.fill(image.empty() ? 0.0 : 1e300);
  s.max.fill(image.empty() ? 0.0 : -1e300);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double v = image.pixels[p * image.channels + std::min(c, image.channels - 1)];
      s.mean[c] += v;
      s.min[c] = std::min(s.min[c], v);
      s.max[c] = std::max(s.max[c], v);
    }
  }
  for (double& m : s.mean) m = pixels == 0 ? 0.0 : m / static_cast<double>(pixels);
  return s;
}

nlohmann::json make_sidecar(const GoldenPaths& paths, const Scene& scene, const ImageF& stored,
                            const std::string& assets_hash, const ImageF* envelope) {
  const ImageStats stats = image_stats(stored);
  std::string scene_rel = paths.relative + paths.scene_file.extension().string();
  nlohmann::json sidecar = {{"scene", scene_rel},
                            {"scene_hash", file_hash(paths.scene_file)},
                            {"assets_hash", assets_hash},
                            {"twin_version", kCpuReferenceVersion},
                            {"sheen_version", SHEEN_VERSION},
                            {"width", scene.width},
                            {"height", scene.height},
                            {"stats", {{"mean", stats.mean}, {"min", stats.min}, {"max", stats.max}}},
                            {"image_hash", hash_hex(content_hash(stored))}};
  if (envelope != nullptr) sidecar["envelope_hash"] = hash_hex(content_hash(*envelope));
  return sidecar;
}

std::string sidecar_text(const nlohmann::json& sidecar) { return sidecar.dump(2) + "\n"; }

std::vector<std::string> changed_fields(const nlohmann::json& before, const nlohmann::json& after) {
  std::set<std::string> keys;
  for (const auto& [key, value] : before.items()) keys.insert(key);
  for (const auto& [key, value] : after.items()) keys.insert(key);
  std::vector<std::string> changed;
  for (const auto& key : keys) {
    if (!before.contains(key) || !after.contains(key) || before[key] != after[key]) changed.push_back(key);
  }
  return changed;
}

}  // namespace sheen

#pragma once
// The JSON sidecar beside each golden image (docs/golden.md, "Sidecar"). It
// holds no timestamps or absolute paths: regenerating an unchanged golden
// gives the same bytes.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/golden_paths.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

struct ImageStats {
  std::array<double, 3> mean{}, min{}, max{};
};
// Over the first three channels (the first channel repeated for grey).
ImageStats image_stats(const ImageF& image);

// scene, scene_hash, assets_hash, twin_version, sheen_version, width, height,
// stats, image_hash, and envelope_hash when `envelope` is given. `stored` is
// the image as the golden file holds it, `envelope` the stored_envelope form.
nlohmann::json make_sidecar(const GoldenPaths& paths, const Scene& scene, const ImageF& stored,
                            const std::string& assets_hash, const ImageF* envelope = nullptr);

// The sidecar file's exact text: 2-space indent, sorted keys, final newline.
std::string sidecar_text(const nlohmann::json& sidecar);

// Top-level keys whose values differ (or exist in only one of the two).
std::vector<std::string> changed_fields(const nlohmann::json& before, const nlohmann::json& after);

}  // namespace sheen

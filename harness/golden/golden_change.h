#pragma once
// What would change if a golden were replaced: one line for `sheen golden`.
#include <string>

#include <nlohmann/json.hpp>

#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// Zero tolerances (threshold 0, no position search): pixels_over_threshold
// counts every pixel that differs at all (beyond the comparator's 1e-6 slack).
Tolerances exact_tolerances();

// e.g. "max 0.0627 at (12,30) ch 2, mean 0.0031, rmse 0.0102, 412 of 3072
// pixels changed, PASS under the scene's tolerances; sidecar: scene_hash, stats".
// `old_sidecar` is null when the stored sidecar is missing or unreadable.
// "envelope unchanged", "envelope missing" or "envelope: N pixels changed";
// `old_envelope` is null when there is no stored envelope.
std::string envelope_summary(const ImageF* old_envelope, const ImageF& new_envelope);

std::string change_summary(const ImageF& old_image, const ImageF& new_image, const Tolerances& scene_tol,
                           const nlohmann::json& old_sidecar, const nlohmann::json& new_sidecar);

}  // namespace sheen

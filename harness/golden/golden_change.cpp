#include "golden/golden_change.h"

#include <fmt/format.h>

#include <algorithm>

#include "compare/compare.h"
#include "golden/golden_sidecar.h"

namespace sheen {
namespace {

std::string pixel_summary(const ImageF& old_image, const ImageF& new_image, const Tolerances& scene_tol) {
  if (old_image.width != new_image.width || old_image.height != new_image.height)
    return fmt::format("size {}x{} -> {}x{}", old_image.width, old_image.height, new_image.width, new_image.height);
  const int channels = std::min(old_image.channels, new_image.channels);
  const CompareResult exact = compare_images(old_image, new_image, exact_tolerances(), channels);
  if (exact.pixels_over_threshold == 0) return "pixels unchanged";
  const CompareResult scene = compare_images(old_image, new_image, scene_tol, channels);
  return fmt::format("max {:.4f} at ({},{}) ch {}, mean {:.3g}, rmse {:.3g}, {} of {} pixels changed, {} under "
                     "the scene's tolerances",
                     exact.max_error, exact.max_x, exact.max_y, exact.max_channel, exact.mean_error, exact.rmse,
                     exact.pixels_over_threshold, exact.pixel_count, verdict_name(scene.verdict));
}

std::string sidecar_summary(const nlohmann::json& old_sidecar, const nlohmann::json& new_sidecar) {
  if (!old_sidecar.is_object()) return "sidecar missing or unreadable";
  const auto fields = changed_fields(old_sidecar, new_sidecar);
  return fields.empty() ? "sidecar unchanged" : fmt::format("sidecar: {}", fmt::join(fields, ", "));
}

}  // namespace

Tolerances exact_tolerances() {
  Tolerances tol;
  tol.threshold = 0.0;
  tol.position_deviation_px = 0;
  tol.allowed_failing_percent = 0.0;
  tol.hard_cap = 0.0;
  tol.warn_threshold = 0.0;
  tol.warn_failing_percent = 0.0;
  return tol;
}

std::string envelope_summary(const ImageF* old_envelope, const ImageF& new_envelope) {
  if (old_envelope == nullptr) return "envelope missing";
  if (old_envelope->width != new_envelope.width || old_envelope->height != new_envelope.height)
    return "envelope resized";
  const CompareResult r = compare_images(*old_envelope, new_envelope, exact_tolerances(), 1);
  return r.pixels_over_threshold == 0 ? "envelope unchanged"
                                      : fmt::format("envelope: {} pixels changed", r.pixels_over_threshold);
}

std::string change_summary(const ImageF& old_image, const ImageF& new_image, const Tolerances& scene_tol,
                           const nlohmann::json& old_sidecar, const nlohmann::json& new_sidecar) {
  return pixel_summary(old_image, new_image, scene_tol) + "; " + sidecar_summary(old_sidecar, new_sidecar);
}

}  // namespace sheen

#include "compare/compare_json.h"

#include <cmath>

namespace sheen {
namespace {

nlohmann::json position(int x, int y, int channel) {
  if (x < 0) return nullptr;
  return {{"x", x}, {"y", y}, {"channel", channel}};
}

nlohmann::json bias_json(const CompareResult& r) {
  nlohmann::json tile = nullptr;
  if (r.bias_channel >= 0)
    tile = {{"x", r.bias_tile_x}, {"y", r.bias_tile_y}, {"channel", r.bias_channel}, {"mean", r.bias_tile_mean}};
  return {{"mean", r.bias_mean},
          {"smooth_pixels", r.smooth_pixels},
          {"max_tile_bias", r.max_tile_bias},
          {"max_tile", tile},
          {"tiles_judged", r.bias_tiles_judged},
          {"tiles_over", r.bias_tiles_over}};
}

}  // namespace

void to_json(nlohmann::json& j, const CompareResult& r) {
  nlohmann::json max_pixel = position(r.max_x, r.max_y, r.max_channel);
  if (!max_pixel.is_null()) {
    max_pixel["reference"] = r.max_reference;
    max_pixel["result"] = r.max_result;
  }
  j = {{"verdict", verdict_name(r.verdict)},
       {"max_error", r.max_error},
       {"max_pixel", max_pixel},
       {"mean_error", r.mean_error},
       {"rmse", r.rmse},
       {"psnr", std::isinf(r.psnr) ? nlohmann::json(nullptr) : nlohmann::json(r.psnr)},
       {"pixel_count", r.pixel_count},
       {"pixels_over_threshold", r.pixels_over_threshold},
       {"pixels_failing", r.pixels_failing},
       {"pixels_allowed", r.pixels_allowed},
       {"pixels_failing_warn", r.pixels_failing_warn},
       {"pixels_allowed_warn", r.pixels_allowed_warn},
       {"max_residual", r.max_residual},
       {"pixels_rescued", r.pixels_rescued},
       {"bias", bias_json(r)},
       {"nonfinite_count", r.nonfinite_count},
       {"first_nonfinite", position(r.nonfinite_x, r.nonfinite_y, r.nonfinite_channel)}};
}

nlohmann::json tolerances_json(const Tolerances& tol) {
  return {{"threshold", tol.threshold},
       {"position_deviation_px", tol.position_deviation_px},
       {"allowed_failing_percent", tol.allowed_failing_percent},
       {"hard_cap", tol.hard_cap},
       {"warn_threshold", tol.warn_threshold},
       {"warn_failing_percent", tol.warn_failing_percent},
       {"edge_threshold", tol.edge_threshold},
       {"bias_threshold", tol.bias_threshold},
       {"bias_tile_px", tol.bias_tile_px}};
}

}  // namespace sheen

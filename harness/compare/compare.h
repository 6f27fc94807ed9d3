#pragma once
// The tolerant image comparator (docs/tolerances.md is the model, exactly).
// Free functions over ImageF in the style of OpenImageIO's ImageBufAlgo:
// explicit thread count, no hidden state, bit-identical results whatever the
// thread count.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "image/image_buf.h"
#include "scene/scene.h"
#include "util/error.h"

namespace sheen {

enum class Verdict { pass, warn, fail };

const char* verdict_name(Verdict verdict);  // "PASS", "WARN", "FAIL"

// Images of different width or height, or with fewer channels than compared.
// It carries idiff's exit code 3 ("images differ in size"), which is also
// ExitCode::input's value, so main.cpp's generic handler exits 3 too.
class SizeMismatch : public Error {
 public:
  static constexpr int kDiffExitCode = 3;
  explicit SizeMismatch(const std::string& message)
      : Error(static_cast<ExitCode>(kDiffExitCode), message) {}
};

struct CompareResult {
  Verdict verdict = Verdict::pass;

  // Tier 1: the largest |reference - result| of any compared channel, first
  // in row-major order on ties (row 0 = top); -1 positions if no finite pixel.
  double max_error = 0.0;
  int max_x = -1;
  int max_y = -1;
  int max_channel = -1;
  double max_reference = 0.0;  // reference value at the maximum
  double max_result = 0.0;     // result value at the maximum

  // Over the compared channels of the finite result pixels; peak 1.
  double mean_error = 0.0;
  double rmse = 0.0;
  double psnr = std::numeric_limits<double>::infinity();  // +inf if identical

  std::int64_t pixel_count = 0;            // width * height
  std::int64_t pixels_over_threshold = 0;  // tier 1 failures
  std::int64_t pixels_failing = 0;         // after tier 2 (threshold)
  std::int64_t pixels_failing_warn = 0;    // after tier 2 (warn_threshold)
  std::int64_t pixels_allowed = 0;         // floor(allowed_failing_percent% of pixel_count)
  std::int64_t pixels_allowed_warn = 0;    // floor(warn_failing_percent% of pixel_count)
  double max_residual = 0.0;  // largest tier-2 residual of a tier-1 failure, 0 if none
  std::int64_t pixels_rescued = 0;  // tier-1 failures (threshold) that tier 2 passes

  // Bias tier (docs/tolerances.md): mean signed error result - reference of
  // the smooth (not edge) finite pixels, per compared channel, over the whole
  // image and per tile of tol.bias_tile_px^2 pixels.
  std::vector<double> bias_mean;
  std::int64_t smooth_pixels = 0;
  std::int64_t bias_tiles_judged = 0;  // tiles at least a quarter smooth
  std::int64_t bias_tiles_over = 0;    // tiles whose |bias| exceeds bias_threshold: FAIL
  double max_tile_bias = 0.0;          // the largest |tile bias|, with its sign
  int bias_tile_x = -1;                // that tile's top-left pixel, -1 if none judged
  int bias_tile_y = -1;
  int bias_channel = -1;
  std::vector<double> bias_tile_mean;  // that tile's bias per channel

  // Non-finite values (NaN, +-inf) in the RESULT's compared channels.
  std::int64_t nonfinite_count = 0;  // pixels
  int nonfinite_x = -1;              // first one in row-major order
  int nonfinite_y = -1;
  int nonfinite_channel = -1;

  // One line, e.g. "PASS max 0.0039 at (12,40) ch 1 ref 0.5000 res 0.5039;
  // mean 1.2e-05; rmse 0.00014; psnr 77.08; over 3; failing 0 (allowed 307)".
  std::string summary() const;
};

// Compares the first `channels` channels. threads = 0: hardware_concurrency.
// `envelope` (docs/tolerances.md, "Tolerance envelope"): one channel, the
// reference's size; pixel p's threshold and warn_threshold become
// threshold + E(p), warn_threshold + E(p) in tier 1 and tier 2 (hard cap and
// allowances unchanged). Null or empty: no envelope.
// Throws SizeMismatch for unequal width/height, too few channels or a
// mismatched envelope, Error(input) naming the pixel for a NaN or infinity in
// the reference or a bad envelope value, and Error(usage) for channels < 1,
// threads < 0, negative tolerances or percentages over 100.
CompareResult compare_images(const ImageF& reference, const ImageF& result,
                             const Tolerances& tol, int channels = 3, int threads = 0,
                             const ImageF* envelope = nullptr);

// RGB: pixels failing after tier 2 (at tol.threshold + E(p)) pure red,
// tier-1 failures rescued by tier 2 yellow, the others the reference's
// luma * 0.3.
ImageF error_mask_image(const ImageF& reference, const ImageF& result,
                        const Tolerances& tol, int channels = 3, int threads = 0,
                        const ImageF* envelope = nullptr);

// RGB: |reference - result| * scale, clamped to [0,1]; non-finite -> 1.
// Output channel k shows compared channel min(k, channels - 1).
ImageF difference_image(const ImageF& reference, const ImageF& result,
                        double scale = 10.0, int channels = 3);

}  // namespace sheen

#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "compare/parallel_rows.h"
#include "compare/local_edge.h"
#include "compare/pixel_error.h"
#include "compare/tile_bias.h"

namespace sheen {
namespace {

// One row's share of every statistic; rows are combined in row order.
struct RowStats {
  double sum_abs = 0.0;
  double sum_sq = 0.0;
  std::int64_t finite_values = 0;
  float max_error = -1.0f;  // below any real error, so the first value sets it
  int max_x = -1, max_channel = -1;
  float max_reference = 0.0f, max_result = 0.0f;
  std::int64_t over = 0, failing = 0, failing_warn = 0;
  float max_residual = 0.0f;       // over tier-1 failures (threshold)
  float max_failing = 0.0f;        // largest residual of a failing pixel (threshold)
  float max_failing_warn = 0.0f;   // the same at warn_threshold
  std::int64_t nonfinite = 0;
  int nonfinite_x = -1, nonfinite_channel = -1;
  int bad_reference_x = -1, bad_reference_channel = -1;
  std::int64_t rescued = 0;  // tier-1 failures (threshold) that tier 2 passes
  BiasRow bias;              // the smooth pixels' signed errors, per tile column
};

int first_nonfinite_channel(const ImageF& image, int x, int y, int channels) {
  for (int c = 0; c < channels; ++c) {
    if (!std::isfinite(image.at(x, y, c))) return c;
  }
  return -1;
}

// Sums, the maximum and tier 1 of one finite pixel; returns e1.
float add_metrics(RowStats& row, const ImagePair& pair, int x, int y) {
  float e1 = 0.0f;
  for (int c = 0; c < pair.channels; ++c) {
    const float ref = pair.reference.at(x, y, c), res = pair.result.at(x, y, c);
    const float d = std::abs(ref - res);
    row.sum_abs += d;
    row.sum_sq += static_cast<double>(d) * d;
    if (d > row.max_error) {
      row.max_error = d;
      row.max_x = x;
      row.max_channel = c;
      row.max_reference = ref;
      row.max_result = res;
    }
    e1 = std::max(e1, d);
  }
  row.finite_values += pair.channels;
  return e1;
}

// Pixel p's two thresholds: the scene's, plus the envelope's E(p).
struct PixelLimits {
  double threshold, warn_threshold;
};

PixelLimits pixel_limits(const ImagePair& pair, const Tolerances& tol, int x, int y) {
  const double e = envelope_at(pair, x, y);
  return {tol.threshold + e, tol.warn_threshold + e};
}

// Tier 2 for a pixel failing tier 1 at the lower of the two thresholds; only
// an edge pixel may be rescued (docs/tolerances.md, "Edges"), elsewhere
// e2 = e1.
void add_residual(RowStats& row, const ImagePair& pair, const Tolerances& tol, const PixelLimits& lim, int x,
                  int y, float e1, bool edge) {
  const float e2 = edge ? position_residual(pair, x, y, tol.position_deviation_px) : e1;
  if (exceeds(e1, lim.threshold)) {
    row.max_residual = std::max(row.max_residual, e2);
    if (!exceeds(e2, lim.threshold)) ++row.rescued;
  }
  if (exceeds(e2, lim.threshold)) {
    ++row.failing;
    row.max_failing = std::max(row.max_failing, e2);
  }
  if (exceeds(e2, lim.warn_threshold)) {
    ++row.failing_warn;
    row.max_failing_warn = std::max(row.max_failing_warn, e2);
  }
}

void add_nonfinite(RowStats& row, int x, int channel) {
  if (row.nonfinite++ == 0) {
    row.nonfinite_x = x;
    row.nonfinite_channel = channel;
  }
  ++row.over;
  ++row.failing;
  ++row.failing_warn;
}

RowStats compare_row(const ImagePair& pair, const Tolerances& tol, int y) {
  RowStats row;
  row.bias = BiasRow(pair.reference.width, tol, pair.channels);
  for (int x = 0; x < pair.reference.width; ++x) {
    if (!pair.finite) {
      const int bad_reference = first_nonfinite_channel(pair.reference, x, y, pair.channels);
      if (bad_reference >= 0 && row.bad_reference_x < 0) {
        row.bad_reference_x = x;
        row.bad_reference_channel = bad_reference;
      }
      const int bad_result = first_nonfinite_channel(pair.result, x, y, pair.channels);
      if (bad_result >= 0) {
        add_nonfinite(row, x, bad_result);
        continue;
      }
    }
    const float e1 = add_metrics(row, pair, x, y);
    const PixelLimits lim = pixel_limits(pair, tol, x, y);
    const bool edge = is_edge(pair, x, y, tol);
    if (!edge) row.bias.add(pair, tol, x, y);
    if (exceeds(e1, lim.threshold)) ++row.over;
    if (exceeds(e1, std::min(lim.threshold, lim.warn_threshold))) add_residual(row, pair, tol, lim, x, y, e1, edge);
  }
  return row;
}

void throw_if_bad_reference(const ImageF& reference, const std::vector<RowStats>& rows) {
  for (std::size_t y = 0; y < rows.size(); ++y) {
    const RowStats& row = rows[y];
    if (row.bad_reference_x < 0) continue;
    throw Error(ExitCode::input,
                fmt::format("reference pixel ({},{}) channel {} is {}; a reference must be finite",
                            row.bad_reference_x, y, row.bad_reference_channel,
                            reference.at(row.bad_reference_x, static_cast<int>(y),
                                         row.bad_reference_channel)));
  }
}

// Sums and maxima in row order: the same whatever the thread count.
void combine_rows(CompareResult& out, const std::vector<RowStats>& rows, RowStats& total) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RowStats& row = rows[i];
    const int y = static_cast<int>(i);
    total.sum_abs += row.sum_abs;
    total.sum_sq += row.sum_sq;
    total.finite_values += row.finite_values;
    if (row.max_error > total.max_error) {
      total.max_error = row.max_error;
      out.max_x = row.max_x;
      out.max_y = y;
      out.max_channel = row.max_channel;
      out.max_reference = row.max_reference;
      out.max_result = row.max_result;
    }
    out.pixels_over_threshold += row.over;
    out.pixels_failing += row.failing;
    out.pixels_failing_warn += row.failing_warn;
    out.pixels_rescued += row.rescued;
    total.max_residual = std::max(total.max_residual, row.max_residual);
    total.max_failing = std::max(total.max_failing, row.max_failing);
    total.max_failing_warn = std::max(total.max_failing_warn, row.max_failing_warn);
    if (row.nonfinite > 0 && out.nonfinite_count == 0) {
      out.nonfinite_x = row.nonfinite_x;
      out.nonfinite_y = y;
      out.nonfinite_channel = row.nonfinite_channel;
    }
    out.nonfinite_count += row.nonfinite;
  }
}

void add_bias(CompareResult& out, const std::vector<RowStats>& rows, const Tolerances& tol, int channels) {
  std::vector<const BiasRow*> bias_rows;
  bias_rows.reserve(rows.size());
  for (const RowStats& row : rows) bias_rows.push_back(&row.bias);
  const TileBias bias = combine_bias_rows(bias_rows, tol, channels);
  out.bias_mean = bias.mean;
  out.smooth_pixels = bias.smooth_pixels;
  out.bias_tiles_judged = bias.tiles_judged;
  out.bias_tiles_over = bias.tiles_over;
  out.max_tile_bias = bias.max_bias;
  out.bias_tile_x = bias.tile_x;
  out.bias_tile_y = bias.tile_y;
  out.bias_channel = bias.channel;
  out.bias_tile_mean = bias.tile_mean;
}

// floor(percent% of count); the epsilon keeps 0.1% of 10000 at 10 whatever
// the rounding of 0.1 did.
std::int64_t allowed_pixels(double percent, std::int64_t count) {
  return static_cast<std::int64_t>(std::floor(percent / 100.0 * static_cast<double>(count) + 1e-9));
}

Verdict decide(const CompareResult& r, const RowStats& total, const Tolerances& tol) {
  if (r.nonfinite_count > 0 || r.bias_tiles_over > 0) return Verdict::fail;
  if (r.pixels_failing <= r.pixels_allowed && !exceeds(total.max_failing, tol.hard_cap))
    return Verdict::pass;
  if (r.pixels_failing_warn <= r.pixels_allowed_warn && !exceeds(total.max_failing_warn, tol.hard_cap))
    return Verdict::warn;
  return Verdict::fail;
}

void finish(CompareResult& out, const RowStats& total, const Tolerances& tol) {
  out.max_error = std::max(0.0f, total.max_error);
  out.max_residual = total.max_residual;
  if (total.finite_values > 0) {
    out.mean_error = total.sum_abs / static_cast<double>(total.finite_values);
    out.rmse = std::sqrt(total.sum_sq / static_cast<double>(total.finite_values));
  }
  // Peak 1 (colour units), as idiff: values above 1 in EXR only lower it.
  out.psnr = out.rmse > 0.0 ? 20.0 * std::log10(1.0 / out.rmse)
                            : std::numeric_limits<double>::infinity();
  out.pixels_allowed = allowed_pixels(tol.allowed_failing_percent, out.pixel_count);
  out.pixels_allowed_warn = allowed_pixels(tol.warn_failing_percent, out.pixel_count);
  out.verdict = decide(out, total, tol);
}

}  // namespace

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return "PASS";
    case Verdict::warn: return "WARN";
    case Verdict::fail: return "FAIL";
  }
  return "FAIL";
}

CompareResult compare_images(const ImageF& reference, const ImageF& result,
                             const Tolerances& tol, int channels, int threads, const ImageF* envelope) {
  check_comparable(reference, result, channels);
  check_tolerances(tol);
  const ImagePair pair{reference, result, channels, checked_envelope(envelope, reference),
                       all_finite(reference, channels) && all_finite(result, channels)};
  std::vector<RowStats> rows(static_cast<std::size_t>(reference.height));
  parallel_rows(reference.height, threads, [&](int y) { rows[y] = compare_row(pair, tol, y); });
  throw_if_bad_reference(reference, rows);
  CompareResult out;
  out.pixel_count = static_cast<std::int64_t>(reference.width) * reference.height;
  RowStats total;
  combine_rows(out, rows, total);
  add_bias(out, rows, tol, channels);
  finish(out, total, tol);
  return out;
}

std::string CompareResult::summary() const {
  std::string line = fmt::format(
      "{} max {:.4f} at ({},{}) ch {} ref {:.4f} res {:.4f}; mean {:.3g}; rmse {:.3g}; psnr {:.2f}; "
      "over {}; failing {} (allowed {}); residual {:.4f}",
      verdict_name(verdict), max_error, max_x, max_y, max_channel, max_reference, max_result,
      mean_error, rmse, psnr, pixels_over_threshold, pixels_failing, pixels_allowed, max_residual);
  if (bias_channel >= 0) {
    line += fmt::format("; bias {:+.5f} (tile {},{} ch {}; {} of {} tiles over)", max_tile_bias, bias_tile_x,
                        bias_tile_y, bias_channel, bias_tiles_over, bias_tiles_judged);
  }
  if (nonfinite_count > 0) {
    line += fmt::format("; nonfinite {}, first at ({},{}) ch {}", nonfinite_count, nonfinite_x,
                        nonfinite_y, nonfinite_channel);
  }
  return line;
}

}  // namespace sheen

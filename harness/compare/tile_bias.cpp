#include "compare/tile_bias.h"

#include <algorithm>
#include <cmath>

namespace sheen {
namespace {

int tile_columns(int width, int tile_px) { return (width + tile_px - 1) / tile_px; }

// One tile row's sums: its rows added in row order.
BiasRow sum_tile_row(const std::vector<const BiasRow*>& rows, std::size_t first, std::size_t end) {
  BiasRow tiles = *rows[first];
  for (std::size_t y = first + 1; y < end; ++y) {
    for (std::size_t i = 0; i < tiles.sums.size(); ++i) tiles.sums[i] += rows[y]->sums[i];
    for (std::size_t i = 0; i < tiles.counts.size(); ++i) tiles.counts[i] += rows[y]->counts[i];
  }
  return tiles;
}

void judge_tile(TileBias& out, const BiasRow& tiles, int column, int tile_y, const Tolerances& tol,
                int channels) {
  const std::int64_t n = tiles.counts[column];
  // A tile mostly of edges says little about a shift: its few smooth pixels
  // are a noisy mean.
  if (n * 4 < static_cast<std::int64_t>(tol.bias_tile_px) * tol.bias_tile_px) return;
  ++out.tiles_judged;
  bool over = false;
  for (int c = 0; c < channels; ++c) {
    const double bias = tiles.sums[static_cast<std::size_t>(column) * channels + c] / static_cast<double>(n);
    over = over || exceeds(std::abs(bias), tol.bias_threshold);
    if (std::abs(bias) <= std::abs(out.max_bias) && out.channel >= 0) continue;
    out.max_bias = bias;
    out.tile_x = column * tol.bias_tile_px;
    out.tile_y = tile_y;
    out.channel = c;
    out.tile_mean.assign(channels, 0.0);
    for (int k = 0; k < channels; ++k)
      out.tile_mean[k] = tiles.sums[static_cast<std::size_t>(column) * channels + k] / static_cast<double>(n);
  }
  if (over) ++out.tiles_over;
}

void add_totals(TileBias& out, const BiasRow& tiles, int channels) {
  for (std::size_t column = 0; column < tiles.counts.size(); ++column) {
    out.smooth_pixels += tiles.counts[column];
    for (int c = 0; c < channels; ++c) out.mean[c] += tiles.sums[column * channels + c];
  }
}

}  // namespace

BiasRow::BiasRow(int width, const Tolerances& tol, int channels)
    : sums(static_cast<std::size_t>(tile_columns(width, tol.bias_tile_px)) * channels, 0.0),
      counts(static_cast<std::size_t>(tile_columns(width, tol.bias_tile_px)), 0) {}

void BiasRow::add(const ImagePair& pair, const Tolerances& tol, int x, int y) {
  const int column = x / tol.bias_tile_px;
  for (int c = 0; c < pair.channels; ++c) {
    sums[static_cast<std::size_t>(column) * pair.channels + c] +=
        static_cast<double>(pair.result.at(x, y, c)) - pair.reference.at(x, y, c);
  }
  ++counts[column];
}

TileBias combine_bias_rows(const std::vector<const BiasRow*>& rows, const Tolerances& tol, int channels) {
  TileBias out;
  out.mean.assign(channels, 0.0);
  const std::size_t tile = static_cast<std::size_t>(tol.bias_tile_px);
  for (std::size_t first = 0; first < rows.size(); first += tile) {
    const BiasRow tiles = sum_tile_row(rows, first, std::min(rows.size(), first + tile));
    for (std::size_t column = 0; column < tiles.counts.size(); ++column)
      judge_tile(out, tiles, static_cast<int>(column), static_cast<int>(first), tol, channels);
    add_totals(out, tiles, channels);
  }
  for (double& m : out.mean) m = out.smooth_pixels > 0 ? m / static_cast<double>(out.smooth_pixels) : 0.0;
  return out;
}

}  // namespace sheen

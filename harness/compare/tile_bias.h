#pragma once
// The bias tier (docs/tolerances.md, "Bias tier"): a systematic shift under
// the per-pixel threshold (a colour scaled by 0.95, a biased normal) moves
// the mean signed error of a whole region far beyond what drivers' rounding
// does. Tiles of bias_tile_px x bias_tile_px pixels aligned at (0,0); per
// tile and compared channel, the mean of result - reference over the tile's
// smooth (not edge) finite pixels.
#include <cstdint>
#include <vector>

#include "compare/pixel_error.h"

namespace sheen {

// One image row's sums, per tile column; rows are combined in row order.
struct BiasRow {
  std::vector<double> sums;           // [column * channels + c]: sum of result - reference
  std::vector<std::int64_t> counts;   // [column]: smooth pixels

  BiasRow() = default;
  BiasRow(int width, const Tolerances& tol, int channels);
  void add(const ImagePair& pair, const Tolerances& tol, int x, int y);  // p is smooth and finite
};

struct TileBias {
  std::int64_t tiles_judged = 0;  // tiles with at least a quarter of a tile's pixels smooth
  std::int64_t tiles_over = 0;    // judged tiles with a channel's |bias| over bias_threshold
  double max_bias = 0.0;          // the judged tiles' largest |bias|, with its sign
  int tile_x = -1, tile_y = -1;   // that tile's top-left pixel; -1 if no tile was judged
  int channel = -1;               // and its channel
  std::vector<double> tile_mean;  // that tile's bias per channel (empty if none)
  std::vector<double> mean;       // result - reference over every smooth pixel, per channel
  std::int64_t smooth_pixels = 0;
};

// rows[y] is image row y. The first tile in row-major order wins a tie.
TileBias combine_bias_rows(const std::vector<const BiasRow*>& rows, const Tolerances& tol, int channels);

}  // namespace sheen

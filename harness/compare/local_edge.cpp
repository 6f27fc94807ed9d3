#include "compare/local_edge.h"

#include <algorithm>

namespace sheen {

float local_variation(const ImageF& image, int x, int y, int radius, int channels) {
  const int x0 = std::max(0, x - radius), x1 = std::min(image.width - 1, x + radius);
  const int y0 = std::max(0, y - radius), y1 = std::min(image.height - 1, y + radius);
  float variation = 0.0f;
  for (int qy = y0; qy <= y1; ++qy) {
    for (int qx = x0; qx <= x1; ++qx) {
      variation = std::max(variation, channel_distance(image, x, y, image, qx, qy, channels));
    }
  }
  return variation;
}

bool is_edge(const ImagePair& pair, int x, int y, const Tolerances& tol) {
  if (tol.edge_threshold <= 0.0) return true;  // no edge rule (grading): nothing to measure
  // Written as "not below" so that the slack counts a variation of exactly
  // edge_threshold as an edge, and edge_threshold 0 makes every pixel one.
  const auto below = [&](const ImageF& image) {
    return local_variation(image, x, y, edge_radius(tol), pair.channels) + kToleranceSlack < tol.edge_threshold;
  };
  return !(below(pair.reference) && below(pair.result));
}

}  // namespace sheen

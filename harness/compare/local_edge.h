#pragma once
// Edges: the pixels where a picture changes within a pixel or so, the only
// places a position deviation can explain a difference (docs/tolerances.md,
// "Edges"). Tier 2 rescues only edge pixels; the bias tier judges only the
// others (smooth pixels).
#include "compare/pixel_error.h"

namespace sheen {

// G(p) = max over q in the (2 radius + 1)^2 window around p, clipped at the
// border, of max_c |image(q,c) - image(p,c)|; +inf if a compared value in the
// window is not finite.
float local_variation(const ImageF& image, int x, int y, int radius, int channels);

// The edge rule's window: tier 2's, and at least 3 x 3 so that the bias tier
// leaves out every pixel next to a silhouette even where d = 0.
inline int edge_radius(const Tolerances& tol) { return tol.position_deviation_px > 1 ? tol.position_deviation_px : 1; }

// p is an edge if G(p) of the reference or of the result is at least
// edge_threshold (less the slack). edge_threshold 0 makes every pixel one.
bool is_edge(const ImagePair& pair, int x, int y, const Tolerances& tol);

}  // namespace sheen

#pragma once
// Grading keeps its own comparison policy (docs/grading.md, "Grading's
// comparator"): marks follow the severity scale and the accepted variants,
// so the rules that make `sheen check` strict about small systematic shifts
// (the edge rule and the bias tier, docs/tolerances.md) are off here.
#include "scene/scene.h"

namespace sheen {

// The scene's tolerances with edge_threshold 0: tier 2 may rescue any pixel,
// and no pixel is smooth, so the bias tier judges no tile.
inline Tolerances grading_tolerances(Tolerances scene) {
  scene.edge_threshold = 0.0;
  return scene;
}

}  // namespace sheen

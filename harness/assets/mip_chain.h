#pragma once
// Mip chains built on the CPU, so GL and the CPU reference share the texels.
// Level n+1 has size max(1, floor(w/2)) x max(1, floor(h/2)) (GL 4.5 compat
// spec 8.14.3, "Mipmapping"). Each texel is the exact box filter of its
// footprint in level n: for an even dimension the two source texels with
// weight 1/2 each; for an odd dimension w = 2k+1 the footprint of destination
// texel x covers source texels 2x, 2x+1, 2x+2 with weights
// (k - x)/(2k+1), k/(2k+1), (x + 1)/(2k+1). Separable (rows, then columns),
// computed in double, rounded to nearest once per level. docs/textures.md.
#include "assets/texture_data.h"

namespace sheen {

MipChain build_mip_chain(const Image8& level0);

}  // namespace sheen

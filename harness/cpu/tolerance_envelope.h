#pragma once
// The tolerance envelope of a scene (docs/tolerances.md, "Tolerance
// envelope"): how far each pixel of the reference may legitimately move on a
// conforming implementation, from renders under the texture models that
// GL 4.5 compatibility spec 8.14 permits (cpu/texture_model.h).
//
//   E(p) = max over q in the 3x3 neighbourhood of p (clipped at the border) of
//          max over v in V1..V3 of max over c of |V_v(q, c) - V_0(q, c)|
//
// c runs over the colour channels (RGB; grey for a one-channel image): alpha
// is not visible in the course harness. The one-pixel dilation covers a flip
// that lands one pixel over on another implementation.
#include <vector>

#include "assets/asset_library.h"
#include "cpu/cpu_renderer.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// One channel, float, the render's size. options.texture_model is ignored
// (V0 is `exact`); PNG scenes compare their quantised k/255 renders, as
// render_cpu returns them.
ImageF render_tolerance_envelope(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options = {});

// The same with V0 already rendered (`exact` = render_cpu with TextureModel::exact).
ImageF render_tolerance_envelope(const Scene& scene, AssetLibrary& assets, const ImageF& exact,
                                 const CpuRenderOptions& options);

// The formula above for given renders (all of one size); throws
// std::invalid_argument for a size mismatch.
ImageF envelope_of(const ImageF& exact, const std::vector<ImageF>& variants);

}  // namespace sheen

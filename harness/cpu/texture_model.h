#pragma once
// Which of the texture-filtering variants that GL 4.5 compatibility spec 8.14
// permits the CPU reference follows (docs/reference.md, "Texture models";
// docs/tolerances.md, "Tolerance envelope"). The goldens use `exact`; the
// other three bound how far a conforming driver may legitimately differ.
namespace sheen {

enum class TextureModel {
  exact,            // V0: 8.14.1's rho (equation 8.7), filters in double precision
  filter_unorm8,    // V1: 8.14.2's weights on a 1/256 grid, each lookup rounded to k/255
  lod_lower_bound,  // V2: rho = max{m_u, m_v}, the least f(x,y) 8.14.1 allows
  lod_upper_bound,  // V3: rho = m_u + m_v, the greatest f(x,y) 8.14.1 allows
};

}  // namespace sheen

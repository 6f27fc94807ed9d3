#pragma once
// The level of detail of a 2D lookup, GL 4.5 compatibility spec 8.14.1,
// written out as the section reads (the plain reference: docs/reference.md).
#include <glm/glm.hpp>

#include "cpu/texture_model.h"

namespace sheen::cpu::plain {

// lambda = log2(rho) with (u_x, v_x) = d(s,t)/dx * size0 and (u_y, v_y) =
// d(s,t)/dy * size0 (equation 8.7): rho = max(|(u_x, v_x)|, |(u_y, v_y)|),
// or for the bound models 8.14.1's f(x, y) = max{m_u, m_v} (lower) or
// m_u + m_v (upper), m_u = max{|u_x|, |u_y|}, m_v = max{|v_x|, |v_y|}.
// rho = 0 gives -infinity; NaN stays NaN (both magnify, 8.14).
double level_of_detail(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                       TextureModel model);

}  // namespace sheen::cpu::plain

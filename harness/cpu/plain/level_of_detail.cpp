#include "cpu/plain/level_of_detail.h"

#include <algorithm>
#include <cmath>

namespace sheen::cpu::plain {

double level_of_detail(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                       TextureModel model) {
  const double ux = dst_dx.x * size0.x, vx = dst_dx.y * size0.y;
  const double uy = dst_dy.x * size0.x, vy = dst_dy.y * size0.y;
  if (model == TextureModel::lod_lower_bound || model == TextureModel::lod_upper_bound) {
    const double mu = std::max(std::abs(ux), std::abs(uy));
    const double mv = std::max(std::abs(vx), std::abs(vy));
    return std::log2(model == TextureModel::lod_lower_bound ? std::max(mu, mv) : mu + mv);
  }
  // Equation 8.7, the reference's definition of log2(rho): log2(rho^2) / 2
  // (one logarithm of the squared lengths, no square root).
  const double rho_squared = std::max(ux * ux + vx * vx, uy * uy + vy * vy);
  return std::log2(rho_squared) / 2.0;
}

}  // namespace sheen::cpu::plain

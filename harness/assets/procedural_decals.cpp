// The built-in decals (procedural.h). Coordinates in the emblem are
// x right, y up, both in [-1,1]; row 0 is the top of the picture.
#include <algorithm>
#include <cmath>

#include "assets/brick_layout.h"
#include "assets/procedural_builders.h"

namespace sheen::builtin {
namespace {

const glm::dvec3 kBurntOrange{191.0 / 255.0, 87.0 / 255.0, 0.0};  // #BF5700
const glm::dvec3 kWhite{1.0};

bool in_ellipse(double x, double y, double cx, double cy, double rx, double ry) {
  const double u = (x - cx) / rx, v = (y - cy) / ry;
  return u * u + v * v < 1.0;
}

bool in_box(double x, double y, double x0, double x1, double y0, double y1) {
  return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

// Horns rise and thin toward their tips, symmetric in x.
bool in_horns(double x, double y) {
  const double a = std::abs(x);
  if (a < 0.22 || a > 0.96) return false;
  const double t = (a - 0.22) / 0.74;
  return std::abs(y - (0.30 + 0.42 * t * t)) < 0.11 * (1.0 - t) + 0.015;
}

// Face narrowing downward to a round muzzle, with ears.
bool in_head(double x, double y) {
  const bool face = y >= -0.62 && y <= 0.42 && std::abs(x) < 0.13 + 0.17 * (y + 0.62) / 1.04;
  return face || in_ellipse(x, y, 0.0, 0.42, 0.30, 0.10) || in_ellipse(x, y, 0.0, -0.62, 0.17, 0.17) ||
         in_ellipse(std::abs(x), y, 0.38, 0.22, 0.14, 0.06);
}

// A white 'F' on the face: asymmetric left/right and top/bottom, so a
// flipped or rotated decal is obvious in a render.
bool in_letter(double x, double y) {
  return in_box(x, y, -0.13, -0.06, -0.34, 0.28) || in_box(x, y, -0.13, 0.13, 0.21, 0.28) ||
         in_box(x, y, -0.13, 0.07, -0.02, 0.05);
}

}  // namespace

Image8 emblem() {
  constexpr int kSize = 256;
  return render_image(kSize, kSize, 4, [](int i, int j) {
    const double x = 2.0 * (i + 0.5) / kSize - 1.0, y = 1.0 - 2.0 * (j + 0.5) / kSize;
    const bool orange = (in_horns(x, y) || in_head(x, y)) && !in_letter(x, y);
    return orange ? kBurntOrange : kWhite;
  });
}

Image8 solid(const glm::dvec3& colour, int size) {
  return render_image(size, size, 4, [&](int, int) { return colour; });
}

Image8 brick_decal() {
  return render_image(kBrickTextureSize, kBrickTextureSize, 4, [](int x, int y) {
    const BrickTexel b = brick_texel(x, y);
    if (b.edge <= 0.0) return glm::dvec3(0.74, 0.72, 0.68);  // mortar
    const double tone = 0.8 + 0.35 * hash01(b.brick, 1);
    const double speckle = 0.94 + 0.12 * hash01(static_cast<std::uint32_t>(y * kBrickTextureSize + x), 2);
    const double bevel = 0.75 + 0.25 * std::min(b.edge / 1.5, 1.0);
    return glm::dvec3(0.60, 0.20, 0.13) * (tone * speckle * bevel);
  });
}

Image8 green_stripes() {
  constexpr int kSize = 128, kStripe = 16;
  return render_image(kSize, kSize, 4, [](int x, int) {
    return (x / kStripe) % 2 == 0 ? glm::dvec3(0.05, 0.55, 0.15) : glm::dvec3(0.85, 0.95, 0.85);
  });
}

}  // namespace sheen::builtin

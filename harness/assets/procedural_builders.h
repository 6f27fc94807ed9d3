#pragma once
// Private to assets/: the generators behind procedural.h and their helpers.
#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

#include "assets/texture_data.h"

namespace sheen::builtin {

// Decals, RGBA8 (procedural_decals.cpp).
Image8 emblem();
Image8 solid(const glm::dvec3& colour, int size);
Image8 brick_decal();
Image8 green_stripes();

// Height maps, 1 channel (procedural_heights.cpp).
Image8 outward_bumps();
Image8 inward_bumps();
Image8 brick_height();
Image8 stripes_height();
Image8 mosaic_height();

// Cube maps (sky_cubes.cpp, debug_cube.cpp).
CubeFaces cloudy_hills();
CubeFaces foggy_desert();
CubeFaces debug_cube();

// Helpers (procedural.cpp).
// [0,1] -> byte, rounded to nearest, clamped.
std::uint8_t to_byte(double v);
// A well-mixed deterministic hash of two integers, in [0,1).
double hash01(std::uint32_t a, std::uint32_t b);
// An image of `channels` channels whose texel (x, y) is colour(x, y) (values
// in [0,1]; for 1 channel the first component; alpha is 1).
Image8 render_image(int width, int height, int channels,
                    const std::function<glm::dvec3(int x, int y)>& colour);
// Six size x size RGBA8 faces whose texel (i, j) is colour(d), d the
// normalised direction cube_face_direction(face, (i+0.5)/size, (j+0.5)/size):
// the picture is a function of direction, so it is continuous across faces.
CubeFaces render_cube_faces(int size, const std::function<glm::dvec3(const glm::dvec3& d)>& colour);

}  // namespace sheen::builtin

#pragma once
// The geometry both renderers draw, built once here so that the GL path and
// the CPU reference rasterise the very same vertices in the same order.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace sheen {

// The course's grid: (steps_u + 1) x (steps_v + 1) vertices over [0,1]^2, the
// `parametric` attribute. Strip i (i = 0..steps_v-1) alternates vertex (j, i)
// and (j, i + 1) for j = 0..steps_u (original-harness.md, "Geometry").
// Values are float, as GL receives them.
struct TorusGrid {
  std::vector<glm::vec2> parametric;
  std::vector<std::vector<std::uint32_t>> strips;
};
TorusGrid make_torus_grid(int steps_u, int steps_v);

// Triangle k of a strip, in GL's order (GL 4.5 compatibility spec 10.1.7,
// "Triangle Strips": vertices k, k+1, k+2; odd k swap the first two so that
// all triangles share one orientation).
std::vector<std::array<std::uint32_t, 3>> strip_triangles(const std::vector<std::uint32_t>& strip);

// Indexed triangles (GL_TRIANGLES).
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // three per triangle
};

// gluSphere(radius 1, slices, stacks) as triangles: the light marker, scaled
// to 0.1 by light_marker_model().
TriangleMesh make_sphere(int slices = 20, int stacks = 20);

// The backdrop: a cube of +-half_size around the world origin; each vertex's
// texture coordinate is its position (original-harness.md, "Backdrop").
TriangleMesh make_backdrop_cube(float half_size = 10.0f);

}  // namespace sheen

#include "mesh/meshes.h"

#include <cmath>
#include <numbers>

namespace sheen {

TorusGrid make_torus_grid(int steps_u, int steps_v) {
  TorusGrid grid;
  const int row = steps_u + 1;
  grid.parametric.reserve(static_cast<std::size_t>(row) * (steps_v + 1));
  for (int i = 0; i <= steps_v; ++i) {
    for (int j = 0; j <= steps_u; ++j) {
      grid.parametric.emplace_back(static_cast<float>(j) / static_cast<float>(steps_u),
                                   static_cast<float>(i) / static_cast<float>(steps_v));
    }
  }
  for (int i = 0; i < steps_v; ++i) {
    std::vector<std::uint32_t> strip;
    strip.reserve(2 * static_cast<std::size_t>(row));
    for (int j = 0; j <= steps_u; ++j) {
      strip.push_back(static_cast<std::uint32_t>(i * row + j));
      strip.push_back(static_cast<std::uint32_t>((i + 1) * row + j));
    }
    grid.strips.push_back(std::move(strip));
  }
  return grid;
}

std::vector<std::array<std::uint32_t, 3>> strip_triangles(const std::vector<std::uint32_t>& strip) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::size_t k = 0; k + 2 < strip.size(); ++k) {
    if (k % 2 == 0) {
      triangles.push_back({strip[k], strip[k + 1], strip[k + 2]});
    } else {
      triangles.push_back({strip[k + 1], strip[k], strip[k + 2]});
    }
  }
  return triangles;
}

TriangleMesh make_sphere(int slices, int stacks) {
  // gluSphere's layout: stacks along z from +z (rho = 0) to -z (rho = pi),
  // slices around z (theta from 0 to 2 pi).
  TriangleMesh mesh;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= stacks; ++i) {
    const double rho = pi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double theta = (j == slices) ? 0.0 : 2.0 * pi * j / slices;
      mesh.positions.emplace_back(static_cast<float>(-std::sin(theta) * std::sin(rho)),
                                  static_cast<float>(std::cos(theta) * std::sin(rho)),
                                  static_cast<float>(std::cos(rho)));
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint32_t>(i * row + j);
      const auto b = static_cast<std::uint32_t>((i + 1) * row + j);
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

TriangleMesh make_backdrop_cube(float half_size) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.positions.emplace_back((k & 1) ? half_size : -half_size, (k & 2) ? half_size : -half_size,
                                (k & 4) ? half_size : -half_size);
  }
  // Two triangles per face; corners named by their bits (x = 1, y = 2, z = 4).
  mesh.indices = {1, 3, 7, 1, 7, 5,   // +x
                  0, 4, 6, 0, 6, 2,   // -x
                  2, 6, 7, 2, 7, 3,   // +y
                  0, 1, 5, 0, 5, 4,   // -y
                  4, 5, 7, 4, 7, 6,   // +z
                  0, 2, 3, 0, 3, 1};  // -z
  return mesh;
}

}  // namespace sheen

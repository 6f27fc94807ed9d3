#include <gtest/gtest.h>

#include <set>

#include "mesh/meshes.h"

namespace sheen {

TEST(Meshes, TorusGridIsFortyStripsOf162Indices) {
  TorusGrid grid = make_torus_grid(80, 40);
  EXPECT_EQ(grid.parametric.size(), 81u * 41u);
  ASSERT_EQ(grid.strips.size(), 40u);
  for (const auto& strip : grid.strips) EXPECT_EQ(strip.size(), 162u);
  // Strip 3 alternates (j, 3) and (j, 4).
  EXPECT_EQ(grid.parametric[grid.strips[3][0]], glm::vec2(0.0f, 3.0f / 40.0f));
  EXPECT_EQ(grid.parametric[grid.strips[3][1]], glm::vec2(0.0f, 4.0f / 40.0f));
  EXPECT_EQ(grid.parametric[grid.strips[3][161]], glm::vec2(1.0f, 4.0f / 40.0f));
}

TEST(Meshes, StripTrianglesKeepOneOrientation) {
  std::vector<std::uint32_t> strip = {0, 1, 2, 3, 4};
  auto triangles = strip_triangles(strip);
  ASSERT_EQ(triangles.size(), 3u);
  EXPECT_EQ(triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(triangles[1], (std::array<std::uint32_t, 3>{2, 1, 3}));
  EXPECT_EQ(triangles[2], (std::array<std::uint32_t, 3>{2, 3, 4}));
}

TEST(Meshes, BackdropCubeCoversSixFacesOutward) {
  TriangleMesh cube = make_backdrop_cube(10.0f);
  ASSERT_EQ(cube.indices.size(), 36u);
  // Each face's two triangles lie in one plane |coordinate| = 10.
  for (std::size_t t = 0; t < 12; ++t) {
    std::set<int> constant_axes;
    for (int axis = 0; axis < 3; ++axis) {
      float a = cube.positions[cube.indices[3 * t]][axis];
      if (cube.positions[cube.indices[3 * t + 1]][axis] == a && cube.positions[cube.indices[3 * t + 2]][axis] == a)
        constant_axes.insert(axis);
    }
    EXPECT_EQ(constant_axes.size(), 1u) << "triangle " << t;
  }
}

TEST(Meshes, SphereVerticesAreOnTheUnitSphere) {
  TriangleMesh sphere = make_sphere(20, 20);
  EXPECT_EQ(sphere.indices.size(), 20u * 20u * 6u);
  for (const auto& p : sphere.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
}

}  // namespace sheen

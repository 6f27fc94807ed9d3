#pragma once
// One draw call as the CPU pipeline holds it: the program (twins, uniforms,
// bound textures), its input geometry and its shaded vertices.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cpu/quad_textures.h"
#include "cpu/shaded_vertex.h"
#include "cpu/twins/twin.h"

namespace sheen::cpu {

struct DrawState {
  const VertexTwin* vertex = nullptr;
  const FragmentTwin* fragment = nullptr;
  DrawUniforms uniforms;
  TwinVariant variant;
  BoundTextures textures;
  bool wireframe = false;  // glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)

  std::vector<glm::dvec3> attributes;                  // one per vertex
  std::vector<std::array<std::uint32_t, 3>> triangles;  // assembled, in draw order (10.1)

  // The vertex twin's outputs, one per attribute, followed by the vertices
  // that clipping made (RasterTriangle::id indexes this).
  std::vector<ShadedVertex> vertices;
};

}  // namespace sheen::cpu

#pragma once
// A cube-map lookup, GL 4.5 compatibility spec 8.13 (face selection, table
// 8.19) then 8.14 on the selected face with CLAMP_TO_EDGE (not seamless:
// TEXTURE_CUBE_MAP_SEAMLESS is off), written out as the sections read.
#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/texture_model.h"

namespace sheen::cpu::plain {

// The face and (s, t) of `direction` (select_cube_face); for the level of
// detail, 8.14.1's u and v are that face's s and t times its size, their
// derivatives taken at this direction from the direction's derivatives by
// the quotient rule: s = (sc / ma + 1) / 2 gives ds = (dsc - sc dma / ma) /
// (2 ma), likewise t (as llvmpipe does).
glm::dvec4 texture_cube(const CubeMips& mips, const glm::dvec3& direction, const glm::dvec3& ddx,
                        const glm::dvec3& ddy, TextureModel model);

}  // namespace sheen::cpu::plain

#pragma once
// Shader file name -> twin. Only the file name counts ("glsl/06_bump_lit.frag"
// and "06_bump_lit.frag" find the same twin).
#include <string_view>

#include "cpu/twins/twin.h"

namespace sheen::cpu {

// nullptr when there is no twin.
const VertexTwin* find_vertex_twin(std::string_view file);
const FragmentTwin* find_fragment_twin(std::string_view file);

}  // namespace sheen::cpu

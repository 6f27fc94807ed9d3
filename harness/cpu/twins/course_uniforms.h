#pragma once
// The student shaders' uniforms by their GLSL names (original-harness.md,
// "Shader interface"), so a twin binds them in one line:
//   const auto [LMa, LMd, LMs, shininess] = lighting(u);
#include "cpu/twins/glsl_quad.h"
#include "cpu/twins/twin.h"

namespace sheen::cpu {

struct Lighting {
  glsl_quad::vec4 LMa, LMd, LMs;  // the same in every fragment
  double shininess;
};

inline Lighting lighting(const DrawUniforms& u) {
  return {u.frame->LMa, u.frame->LMd, u.frame->LMs, u.frame->shininess};
}

}  // namespace sheen::cpu

// Twin of glsl/00_red.frag.
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings&, const DrawUniforms&, const TwinVariant&, QuadTextures&) {
  return vec4(1.0, 0.0, 0.0, 1.0);
}

}  // namespace

const FragmentTwin kRed00 = {"00_red.frag", frag_main, 0, 0, 0};

}  // namespace sheen::cpu

#include "grade/object_mask.h"

namespace sheen {
namespace {

// The reference torus.vert's surface point only (glsl/torus.vert): the
// mask must not depend on the student's vertex shader.
constexpr const char* kMaskVertex = R"(attribute vec2 parametric;
uniform vec2 torusInfo;
void main()
{
  float phi = 6.28318530717959 * parametric.x;
  float theta = 6.28318530717959 * parametric.y;
  vec3 N = vec3(cos(phi) * cos(theta), sin(phi) * cos(theta), sin(theta));
  vec3 position = vec3(torusInfo.x * cos(phi), torusInfo.x * sin(phi), 0.0) + torusInfo.y * N;
  gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0);
}
)";

constexpr const char* kMaskFragment = "void main() { gl_FragColor = vec4(1.0); }\n";

}  // namespace

ImageF object_mask(GlRenderer& renderer, const Scene& scene) {
  Scene flat = scene;
  flat.format = OutputFormat::png;
  flat.backdrop = false;
  flat.background_color = glm::dvec3(0.0);
  flat.msaa_samples = 1;
  const ShaderPair shaders{{"object_mask.vert", kMaskVertex}, {"object_mask.frag", kMaskFragment}};
  const ImageF image = renderer.render(flat, shaders).image;
  ImageF mask(image.width, image.height, 1);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) mask.at(x, y) = image.at(x, y, 0) > 0.5f ? 1.0f : 0.0f;
  return mask;
}

}  // namespace sheen

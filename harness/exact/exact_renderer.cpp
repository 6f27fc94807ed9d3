#include "exact/exact_renderer.h"

#include "util/error.h"

namespace sheen {

// Placeholder until the ray tracer lands: refuses rather than pretends.
ImageF render_exact(const Scene& scene, AssetLibrary&, const ExactRenderOptions&) {
  throw Error(ExitCode::usage, scene.name + ": --renderer exact is not implemented yet");
}

}  // namespace sheen

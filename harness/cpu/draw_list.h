#pragma once
// The course's draws for a scene (original-harness.md, "Geometry and draw"),
// in order: the torus (triangle strips, torus.vert + the scene's fragment
// shader), the light marker if scene.light.marker, the backdrop cube if
// scene.backdrop. Uniforms come from the SceneFrame; each draw binds only the
// textures its fragment twin reads, the very mip levels the GL path uploads.
#include <vector>

#include "assets/asset_library.h"
#include "cpu/draw_state.h"
#include "scene/scene.h"
#include "scene/scene_frame.h"

namespace sheen::cpu {

// `frame` must outlive the draws (their uniforms point to it). The torus
// draw's twins run as `variant` (the reference by default; the internal
// programs have no variants). Error(ExitCode::input) for a shader without a twin.
std::vector<DrawState> make_draws(const Scene& scene, const SceneFrame& frame, AssetLibrary& assets,
                                  const TwinVariant& variant = {});

}  // namespace sheen::cpu

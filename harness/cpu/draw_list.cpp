#include "cpu/draw_list.h"

#include "cpu/twins/twin_registry.h"
#include "cpu/twins/twins.h"
#include "mesh/meshes.h"
#include "util/error.h"

namespace sheen::cpu {
namespace {

BoundTextures bind_textures(unsigned samplers, const Scene& scene, AssetLibrary& assets) {
  const std::filesystem::path base = scene.file.parent_path();
  BoundTextures t;
  if (samplers & unit_bit(kNormalMapUnit)) {
    t.unit2d[kNormalMapUnit] = &assets.normal_map_mips(scene.height_map, scene.bump_scale, base);
  }
  if (samplers & unit_bit(kDecalUnit)) t.unit2d[kDecalUnit] = &assets.decal_mips(scene.decal, base);
  // heightField (unit 2) is declared by the course but read by no twin.
  if (samplers & unit_bit(kEnvmapUnit)) t.cube = &assets.cube_mips(scene.environment, base);
  return t;
}

DrawState make_draw(const VertexTwin& vertex, const FragmentTwin& fragment, const SceneFrame& frame,
                    const glm::dmat4& mvp) {
  DrawState d;
  d.vertex = &vertex;
  d.fragment = &fragment;
  d.uniforms.frame = &frame;
  d.uniforms.mvp = mvp;
  return d;
}

// GL_TRIANGLES (10.1.8): consecutive index triples.
void set_mesh(const TriangleMesh& mesh, DrawState& d) {
  for (const glm::vec3& p : mesh.positions) d.attributes.emplace_back(p);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    d.triangles.push_back({mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
  }
}

DrawState torus_draw(const Scene& scene, const SceneFrame& frame) {
  const VertexTwin* vertex = find_vertex_twin(scene.vertex_shader);
  if (vertex == nullptr) {
    throw Error(ExitCode::input, scene.vertex_shader + ": no CPU reference twin for this vertex shader");
  }
  const FragmentTwin* fragment = find_fragment_twin(scene.fragment_shader);
  if (fragment == nullptr) {
    throw Error(ExitCode::input, scene.fragment_shader + ": no CPU reference twin for this fragment shader");
  }
  DrawState d = make_draw(*vertex, *fragment, frame, frame.model_view_projection);
  d.wireframe = scene.wireframe;  // the torus only, as the GL path does
  const TorusGrid grid = make_torus_grid(scene.steps_u, scene.steps_v);
  for (const glm::vec2& p : grid.parametric) d.attributes.emplace_back(p, 0.0);
  for (const auto& strip : grid.strips) {  // GL_TRIANGLE_STRIP, 10.1.7
    for (const auto& tri : strip_triangles(strip)) d.triangles.push_back(tri);
  }
  return d;
}

}  // namespace

std::vector<DrawState> make_draws(const Scene& scene, const SceneFrame& frame, AssetLibrary& assets,
                                  const TwinVariant& variant) {
  std::vector<DrawState> draws;
  draws.push_back(torus_draw(scene, frame));
  draws.back().variant = variant;
  if (scene.light.marker) {
    draws.push_back(make_draw(kMarkerVert, kMarkerFrag, frame, frame.view_projection * light_marker_model(frame)));
    set_mesh(make_sphere(20, 20), draws.back());
  }
  if (scene.backdrop) {
    draws.push_back(make_draw(kBackdropVert, kBackdropFrag, frame, frame.view_projection));
    set_mesh(make_backdrop_cube(10.0f), draws.back());
  }
  for (DrawState& d : draws) d.textures = bind_textures(d.fragment->samplers, scene, assets);
  return draws;
}

}  // namespace sheen::cpu

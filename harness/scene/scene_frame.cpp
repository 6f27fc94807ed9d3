#include "scene/scene_frame.h"

#include <glm/gtc/matrix_transform.hpp>

namespace sheen {
namespace {

constexpr double kLightMarkerRadius = 0.1;  // original-harness.md, "Light"

glm::dvec3 to_object_space(const glm::dmat4& inverse_model, const glm::dvec3& world) {
  glm::dvec4 p = inverse_model * glm::dvec4(world, 1.0);
  return glm::dvec3(p) / p.w;
}

}  // namespace

SceneFrame make_scene_frame(const Scene& scene) {
  SceneFrame f;
  f.object_to_world = scene.object_to_world;
  f.model = glm::translate(glm::dmat4(1.0), scene.object_translation) * glm::dmat4(scene.object_to_world);
  f.view = glm::lookAt(scene.camera.eye, scene.camera.at, scene.camera.up);
  const double aspect = static_cast<double>(scene.width) / scene.height;
  f.projection = glm::perspective(glm::radians(scene.camera.fov_y_degrees), aspect,
                                  scene.camera.near_plane, scene.camera.far_plane);
  f.model_view = f.view * f.model;
  f.model_view_projection = f.projection * f.model_view;
  f.view_projection = f.projection * f.view;

  const glm::dmat4 inverse_model = glm::inverse(f.model);
  f.light_position = to_object_space(inverse_model, scene.light.position);
  f.eye_position = to_object_space(inverse_model, scene.camera.eye);
  f.torus_info = {scene.major_radius, scene.minor_radius};

  const glm::dvec3 lc = scene.light.color;
  f.LMa = glm::dvec4(lc * scene.material.ambient, 1.0);
  f.LMd = glm::dvec4(lc * scene.material.diffuse, 1.0);
  f.LMs = glm::dvec4(lc * scene.material.specular, 1.0);
  f.shininess = scene.material.shininess;

  f.light_world = scene.light.position;
  f.light_color = lc;
  return f;
}

glm::dmat4 light_marker_model(const SceneFrame& frame) {
  return glm::scale(glm::translate(glm::dmat4(1.0), frame.light_world), glm::dvec3(kLightMarkerRadius));
}

}  // namespace sheen

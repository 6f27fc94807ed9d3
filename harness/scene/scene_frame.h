#pragma once
// What both renderers derive from a Scene before drawing: the matrices and the
// uniform values of original-harness.md ("Shader interface"). Computed once,
// in double, here only, so the GL path and the CPU reference cannot disagree
// about the inputs of a shader.
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace sheen {

struct SceneFrame {
  glm::dmat4 model{1.0};       // object -> world
  glm::dmat4 view{1.0};        // world -> eye (lookAt)
  glm::dmat4 projection{1.0};  // eye -> clip (perspective, GL conventions)
  glm::dmat4 model_view{1.0};
  glm::dmat4 model_view_projection{1.0};  // gl_ModelViewProjectionMatrix
  glm::dmat4 view_projection{1.0};        // backdrop and light marker

  // Uniforms of the student shaders.
  glm::dvec3 light_position{0.0};  // lightPosition, object space
  glm::dvec3 eye_position{0.0};    // eyePosition, object space
  glm::dvec2 torus_info{0.0};      // (R, r)
  glm::dvec4 LMa{0.0}, LMd{0.0}, LMs{0.0};  // light colour * material, alpha 1
  double shininess = 0.0;
  glm::dmat3 object_to_world{1.0};

  glm::dvec3 light_world{0.0};  // marker centre
  glm::dvec3 light_color{0.0};  // marker colour
};

SceneFrame make_scene_frame(const Scene& scene);

// The light marker's model matrix: translate to the light, radius 0.1.
glm::dmat4 light_marker_model(const SceneFrame& frame);

}  // namespace sheen

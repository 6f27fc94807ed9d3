#pragma once
// Cube-map face selection and its inverse, GL 4.5 compatibility spec 8.13
// ("Cube Map Texture Selection", table 8.19). Used by the procedural cube maps
// (texel -> direction) and by the CPU reference sampler (direction -> texel),
// so both agree with what GL does with the uploaded faces.
#include <glm/glm.hpp>

namespace sheen {

// Face indices in GL order: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
struct CubeFaceCoord {
  int face = 0;
  double s = 0.0;  // in [0,1], s = (sc / |ma| + 1) / 2
  double t = 0.0;  // in [0,1], t = (tc / |ma| + 1) / 2; t = 0 is image row 0
};

// The major axis is the coordinate of largest magnitude; ties go to x, then
// y (as Mesa does). A zero vector selects +x with s = t = 0.5.
CubeFaceCoord select_cube_face(const glm::dvec3& direction);

// The (unnormalised) direction whose face coordinate is (face, s, t).
glm::dvec3 cube_face_direction(int face, double s, double t);

}  // namespace sheen

#include "cpu/plain/cube_map.h"

#include <cmath>

#include "cpu/plain/texture_filter.h"

namespace sheen::cpu::plain {
namespace {

// Table 8.19's sc, tc and ma of `face` as functions of a direction r, ma
// signed so that it is |major axis| for the directions that select the face.
// Linear in r, so the same function of dr is their derivative.
struct FaceAxes {
  double sc, tc, ma;
};
FaceAxes table_8_19(int face, const glm::dvec3& r) {
  switch (face) {
    case 0: return {-r.z, -r.y, r.x};   // +x
    case 1: return {r.z, -r.y, -r.x};   // -x
    case 2: return {r.x, r.z, r.y};     // +y
    case 3: return {r.x, -r.z, -r.y};   // -y
    case 4: return {r.x, -r.y, r.z};    // +z
    default: return {-r.x, -r.y, -r.z};  // -z
  }
}

// 8.13: the major axis is the component of largest magnitude (ties to x,
// then y, as Mesa; the zero vector selects +x); its sign picks the face.
int major_axis_face(const glm::dvec3& r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  if (ax >= ay && ax >= az) return r.x >= 0.0 ? 0 : 1;
  if (ay >= az) return r.y >= 0.0 ? 2 : 3;
  return r.z >= 0.0 ? 4 : 5;
}

// d(s, t) along dr at direction r on `face`, by the quotient rule.
glm::dvec2 face_derivative(int face, const glm::dvec3& r, const glm::dvec3& dr) {
  const FaceAxes a = table_8_19(face, r), d = table_8_19(face, dr);
  return {(d.sc - a.sc * d.ma / a.ma) / (2.0 * a.ma), (d.tc - a.tc * d.ma / a.ma) / (2.0 * a.ma)};
}

}  // namespace

glm::dvec4 texture_cube(const CubeMips& mips, const glm::dvec3& direction, const glm::dvec3& ddx,
                        const glm::dvec3& ddy, TextureModel model) {
  const int face = major_axis_face(direction);
  const FaceAxes a = table_8_19(face, direction);
  // Equation 8.11: s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 (the centre for the zero vector).
  const glm::dvec2 st = a.ma == 0.0 ? glm::dvec2(0.5) : glm::dvec2((a.sc / a.ma + 1.0) / 2.0, (a.tc / a.ma + 1.0) / 2.0);
  return texture_2d(mips[static_cast<std::size_t>(face)], Wrap::clamp_to_edge, st, face_derivative(face, direction, ddx),
                    face_derivative(face, direction, ddy), model);
}

}  // namespace sheen::cpu::plain

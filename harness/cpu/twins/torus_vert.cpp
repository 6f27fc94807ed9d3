// Twin of glsl/torus.vert, line by line, in double.
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl;

const double PI = 3.14159265358979;

// The decal's tiling (TwinVariant: factor signs and order).
vec2 texcoord(const vec2& parametric, const TwinVariant& variant) {
  if (variant.fault == TwinFault::decal_1x1) return parametric;
  const double s = variant.s_sign * 6.0 * parametric.x;
  const double t = variant.t_sign * 2.0 * parametric.y;
  return variant.swap_uv ? vec2(t, s) : vec2(s, t);
}

// Object space, before M: the sum of unit vectors (choices A and B; B
// rebuilds it per fragment and ignores this) or the literal average.
vec3 half_vector(const vec3& toLight, const vec3& toEye, const TwinVariant& variant) {
  if (variant.half_angle == HalfAngleMode::unnormalised_average) return (toLight + toEye) / 2.0;
  return safeNormalize(toLight) + safeNormalize(toEye);
}

void torus_vert(const glm::dvec3& attribute, const DrawUniforms& u, const TwinVariant& variant,
                ShadedVertex& out) {
  const vec2 parametric = vec2(attribute);
  const vec3 lightPosition = u.frame->light_position;
  const vec3 eyePosition = u.frame->eye_position;
  const vec2 torusInfo = u.frame->torus_info;
  TorusVaryings v;

  double phi = 2.0 * PI * parametric.x;    // around the ring
  double theta = 2.0 * PI * parametric.y;  // around the tube
  double R = torusInfo.x;
  double r = torusInfo.y;

  vec3 N = vec3(std::cos(phi) * std::cos(theta), std::sin(phi) * std::cos(theta), std::sin(theta));
  vec3 position = vec3(R * std::cos(phi), R * std::sin(phi), 0.0) + r * N;

  vec3 T = vec3(-std::sin(phi), std::cos(phi), 0.0);
  vec3 B = vec3(-std::sin(theta) * std::cos(phi), -std::sin(theta) * std::sin(phi), std::cos(theta));

  v.c0 = double(variant.tangent_x_sign) * -T;
  v.c1 = double(variant.tangent_y_sign) * B;
  v.c2 = variant.fault == TwinFault::inward_normals ? -N : N;
  mat3 M = mat3(v.c0, v.c1, v.c2);  // surface -> object

  v.normalMapTexCoord = texcoord(parametric, variant);

  // The fault surface_point_m_position lights the point M * position.
  const vec3 lit = variant.fault == TwinFault::surface_point_m_position ? M * position : position;
  vec3 toLight = lightPosition - lit;
  vec3 toEye = eyePosition - lit;
  v.lightDirection = toLight * M;  // transpose(M) * v: object -> surface
  v.eyeDirection = toEye * M;
  v.halfAngle = half_vector(toLight, toEye, variant) * M;

  out.clip = u.mvp * vec4(position, 1.0);  // gl_ModelViewProjectionMatrix
  store_varyings(v, out.varyings.data());
}

}  // namespace

const VertexTwin kTorusVert = {"torus.vert", torus_vert, kTorusVaryingCount};

}  // namespace sheen::cpu

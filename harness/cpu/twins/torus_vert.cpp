// Twin of glsl/torus.vert, line by line, in double.
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl;

const double PI = 3.14159265358979;

void torus_vert(const glm::dvec3& attribute, const DrawUniforms& u, const TwinVariant&,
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

  v.c0 = -T;
  v.c1 = B;
  v.c2 = N;
  mat3 M = mat3(v.c0, v.c1, v.c2);  // surface -> object

  v.normalMapTexCoord = vec2(-6.0 * parametric.x, 2.0 * parametric.y);

  vec3 toLight = lightPosition - position;
  vec3 toEye = eyePosition - position;
  v.lightDirection = toLight * M;  // transpose(M) * v: object -> surface
  v.eyeDirection = toEye * M;
  v.halfAngle = (safeNormalize(toLight) + safeNormalize(toEye)) * M;

  out.clip = u.mvp * vec4(position, 1.0);  // gl_ModelViewProjectionMatrix
  store_varyings(v, out.varyings.data());
}

}  // namespace

const VertexTwin kTorusVert = {"torus.vert", torus_vert, kTorusVaryingCount};

}  // namespace sheen::cpu

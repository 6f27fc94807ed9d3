#pragma once
// The helper functions that glsl/*.vert and glsl/*.frag declare, written once
// (every shader carries its own copy, with identical text): per vertex in
// glsl::, per quad of fragments in glsl_quad:: (the same expressions).
#include "cpu/twins/glsl.h"
#include "cpu/twins/glsl_quad.h"
#include "cpu/twins/twin.h"

namespace sheen::cpu::glsl {

// Unit vector, or zero for a (near) zero vector: never divides by zero.
inline vec3 safeNormalize(vec3 v) {
  double len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

}  // namespace sheen::cpu::glsl

namespace sheen::cpu::glsl_quad {

inline vec3 safeNormalize(vec3 v) {
  real len2 = dot(v, v);
  return choose(len2 > 1.0e-30, v * inversesqrt(len2), vec3(0.0));
}

// pow(NdotH, shininess) where the light reaches the surface, else 0; never
// pow(0, 0). `shininess` is the uniform the GLSL reads. pow, the costliest
// call, runs only in the `shaded` fragments (QuadTextures::shaded): no
// texture coordinate depends on the specular term, so the others' value
// reaches nothing (they read 0).
inline real blinn(real NdotL, real NdotH, double shininess, unsigned shaded) {
  const unsigned lit = lane_bits((NdotL > 0.0) & (NdotH > 0.0)) & shaded;
  real specular = broadcast(0.0);
  for (int k = 0; k < kLanes; ++k) {
    if (lit & (1u << k)) specular[k] = std::pow(NdotH[k], shininess);
  }
  return specular;
}

// The terms a named fault (TwinVariant::fault) replaces, each the
// reference's expression unless that fault is modelled.
// The N.L the specular guard tests: without the guard every fragment is lit.
inline real specularGuard(real NdotL, const TwinVariant& variant) {
  return variant.fault == TwinFault::no_specular_guard ? broadcast(1.0) : NdotL;
}

inline vec3 fragmentLight(vec3 lightDirection, const TwinVariant& variant) {
  return variant.fault == TwinFault::light_unnormalised ? lightDirection : safeNormalize(lightDirection);
}

// [0,1] texel -> [-1,1] normal; renormalised after filtering.
inline vec3 unpackNormal(vec4 texel, const TwinVariant& variant) {
  if (variant.fault == TwinFault::normal_map_not_unpacked) return safeNormalize(vec3(texel));
  return safeNormalize(2.0 * vec3(texel) - 1.0);
}

// eyeDirection points from the surface to the eye; reflect() wants the
// incident direction, from the eye to the surface.
inline vec3 reflectedEye(vec3 eyeDirection, vec3 N, const TwinVariant& variant) {
  if (variant.fault == TwinFault::reflection_mirrored) return reflect(eyeDirection, N);
  if (variant.fault == TwinFault::reflection_along_normal) return N;
  return reflect(-eyeDirection, N);
}

// Surface -> object -> world (objectToWorld: the model's rotation).
inline vec3 reflectionWorld(const mat3& objectToWorld, const mat3& frame, vec3 R, const TwinVariant& variant) {
  if (variant.fault == TwinFault::no_object_to_world) return frame * R;
  return objectToWorld * (frame * R);
}

// The unit half-angle vector in surface space (TwinVariant::half_angle):
// choice B rebuilds it from the interpolated light and eye directions; the
// others renormalise the interpolated halfAngle varying.
inline vec3 fragmentHalfAngle(vec3 lightDirection, vec3 halfAngle, vec3 eyeDirection, const TwinVariant& variant) {
  if (variant.half_angle == HalfAngleMode::per_fragment)
    return safeNormalize(safeNormalize(lightDirection) + safeNormalize(eyeDirection));
  return safeNormalize(halfAngle);
}

}  // namespace sheen::cpu::glsl_quad

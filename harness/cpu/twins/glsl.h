#pragma once
// GLSL 1.10 built-ins over GLM in double for the vertex twins, so that a
// twin reads line by line like its shader (GLSL 1.10 spec, chapter 8; the
// fragment twins' quad types are glsl_quad.h). GLM's operators already have
// GLSL's meaning: vec * mat is transpose(mat) * vec, mat3(a, b, c) takes
// columns, vec3(vec4) drops w.
#include <cmath>

#include <glm/glm.hpp>


namespace sheen::cpu::glsl {

using vec2 = glm::dvec2;
using vec3 = glm::dvec3;
using vec4 = glm::dvec4;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;

using glm::dot;
using glm::normalize;
using glm::reflect;  // I - 2 dot(N, I) N (8.4)

// 8.3: max(x, y) returns y if x < y, otherwise x.
inline double max(double x, double y) { return x < y ? y : x; }
inline double pow(double x, double y) { return std::pow(x, y); }
inline double inversesqrt(double x) { return 1.0 / std::sqrt(x); }

}  // namespace sheen::cpu::glsl

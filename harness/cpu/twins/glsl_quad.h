#pragma once
// GLSL 1.10 types and built-ins for the fragment twins (GLSL 1.10 spec,
// chapter 8): each value holds one double per fragment of the 2x2 quad
// (cpu/lanes.h), so a twin runs once per quad, all four fragments in
// lockstep, and reads line by line like its shader. `real` is GLSL's float.
// Every operation is GLM's (glsl.h, the vertex twins' types) with the same
// operand order lane by lane, so the results are GLM's bits: dot sums
// left to right, normalize is v * inversesqrt(dot(v, v)), mat3 * v sums
// columns. Uniforms (glm::dvec*) convert by broadcasting. Control flow that
// could differ between fragments is written as per-lane selects (max,
// conditionals); the twins branch only on uniforms.
#include <concepts>

#include <glm/glm.hpp>

#include "cpu/lanes.h"
#include "cpu/quad_textures.h"

namespace sheen::cpu::glsl_quad {

using real = Lanes;

struct vec3;
struct vec4;
struct texel;

struct vec2 {
  real x, y;
  vec2(real x_, real y_) : x(x_), y(y_) {}
};

struct vec3 {
  real x, y, z;
  vec3(real x_, real y_, real z_) : x(x_), y(y_), z(z_) {}
  explicit vec3(double s) : vec3(broadcast(s), broadcast(s), broadcast(s)) {}
  vec3(double x_, double y_, double z_) : vec3(broadcast(x_), broadcast(y_), broadcast(z_)) {}
  vec3(const glm::dvec3& u) : vec3(u.x, u.y, u.z) {}  // a uniform
  explicit vec3(const vec4& v);
  explicit vec3(const texel& t);
};

struct vec4 {
  real x, y, z, w;
  vec4(real x_, real y_, real z_, real w_) : x(x_), y(y_), z(z_), w(w_) {}
  vec4(double x_, double y_, double z_, double w_) : vec4(broadcast(x_), broadcast(y_), broadcast(z_), broadcast(w_)) {}
  vec4(const vec3& v, double w_) : vec4(v.x, v.y, v.z, broadcast(w_)) {}
  vec4(const glm::dvec4& u) : vec4(u.x, u.y, u.z, u.w) {}  // a uniform
};

inline vec3::vec3(const vec4& v) : vec3(v.x, v.y, v.z) {}

// Columns, as GLSL's mat3(a, b, c).
struct mat3 {
  vec3 c0, c1, c2;
  mat3(const vec3& a, const vec3& b, const vec3& c) : c0(a), c1(b), c2(c) {}
  mat3(const glm::dmat3& u) : c0(u[0]), c1(u[1]), c2(u[2]) {}  // a uniform
};

// Component-wise arithmetic; a scalar operand is a real or a double.
template <class S>
concept Scalar = std::same_as<S, real> || std::same_as<S, double>;

inline vec3 operator-(const vec3& a) { return {-a.x, -a.y, -a.z}; }
inline vec3 operator+(const vec3& a, const vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(const vec3& a, const vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(const vec3& a, const vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
template <Scalar S>
vec3 operator*(const vec3& a, S s) { return {a.x * s, a.y * s, a.z * s}; }
template <Scalar S>
vec3 operator*(S s, const vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
template <Scalar S>
vec3 operator-(const vec3& a, S s) { return {a.x - s, a.y - s, a.z - s}; }

// 5.11: m * v, the columns weighted by v's components.
inline vec3 operator*(const mat3& m, const vec3& v) {
  return {m.c0.x * v.x + m.c1.x * v.y + m.c2.x * v.z, m.c0.y * v.x + m.c1.y * v.y + m.c2.y * v.z,
          m.c0.z * v.x + m.c1.z * v.y + m.c2.z * v.z};
}

inline real dot(const vec3& a, const vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline real inversesqrt(const real& x) { return 1.0 / sqrt(x); }
inline vec3 normalize(const vec3& v) { return v * inversesqrt(dot(v, v)); }
inline vec3 reflect(const vec3& I, const vec3& N) { return I - N * dot(N, I) * 2.0; }  // 8.4

// 8.3: max(x, y) returns y if x < y, otherwise x.
inline real max(const real& x, double y) { return select(x < y, broadcast(y), x); }

// Per lane: condition ? a : b (GLSL's ?: where the condition may differ
// between the fragments of a quad).
inline vec3 choose(LaneMask condition, const vec3& a, const vec3& b) {
  return {select(condition, a.x, b.x), select(condition, a.y, b.y), select(condition, a.z, b.z)};
}

struct sampler2D {
  QuadTextures* textures;
  int unit;
};
struct samplerCube {
  QuadTextures* textures;
  int unit;
};

// 8.7: texture lookups with implicit derivatives (quad_textures.h). The
// result is filtered where the twin reads it, at once: as a vec3 only red,
// green and blue are filtered (the unused alpha is what a GLSL compiler
// leaves out too), as a vec4 all four. Read each result once.
struct texel {
  QuadTextures* textures;
  int unit;
  bool cube;
  QuadCoord3 coord;  // (s, t, unused) for 2D

  vec4 read(int channels) const {
    const QuadColor c = cube ? textures->textureCube(unit, coord, channels)
                             : textures->texture2D(unit, {coord[0], coord[1]}, channels);
    return {c[0], c[1], c[2], c[3]};
  }
  operator vec4() const { return read(4); }
};

inline vec3::vec3(const texel& t) : vec3(t.read(3)) {}

inline texel texture2D(const sampler2D& s, const vec2& coord) {
  return {s.textures, s.unit, false, {coord.x, coord.y, broadcast(0.0)}};
}
inline texel textureCube(const samplerCube& s, const vec3& coord) {
  return {s.textures, s.unit, true, {coord.x, coord.y, coord.z}};
}

}  // namespace sheen::cpu::glsl_quad

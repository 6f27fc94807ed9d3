// torus.vert: rolls the [0,1]^2 grid into a torus (task 0) and sends the
// surface-space vectors the fragment shaders need (tasks 1-9).
// GLSL 1.10, the course's interface (original-harness.md). docs/shading.md
// gives the equations; harness/cpu/twins/torus_vert.cpp is the C++ twin.

attribute vec2 parametric;

uniform vec3 lightPosition;  // object space
uniform vec3 eyePosition;    // object space
uniform vec2 torusInfo;      // (R, r)

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;
varying vec3 halfAngle;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

const float PI = 3.14159265358979;

// Unit vector, or zero for a (near) zero vector: never divides by zero.
vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

void main()
{
  float phi = 2.0 * PI * parametric.x;    // around the ring
  float theta = 2.0 * PI * parametric.y;  // around the tube
  float R = torusInfo.x;
  float r = torusInfo.y;

  // F(u,v) = ((R + r cos theta) cos phi, (R + r cos theta) sin phi, r sin theta)
  vec3 N = vec3(cos(phi) * cos(theta), sin(phi) * cos(theta), sin(theta));
  vec3 position = vec3(R * cos(phi), R * sin(phi), 0.0) + r * N;

  // The analytic unit frame: dF/dphi and dF/dtheta normalised by hand, so it
  // stays defined where a gradient vanishes (R + r cos theta = 0, r = 0).
  vec3 T = vec3(-sin(phi), cos(phi), 0.0);
  vec3 B = vec3(-sin(theta) * cos(phi), -sin(theta) * sin(phi), cos(theta));

  // s = -6u runs against phi, so the surface x axis is -T (the normal map's
  // and the decal's s axis agree); y is B, z is the outward normal N.
  c0 = -T;
  c1 = B;
  c2 = N;
  mat3 M = mat3(c0, c1, c2);  // surface -> object

  normalMapTexCoord = vec2(-6.0 * parametric.x, 2.0 * parametric.y);

  vec3 toLight = lightPosition - position;
  vec3 toEye = eyePosition - position;
  lightDirection = toLight * M;  // transpose(M) * v: object -> surface
  eyeDirection = toEye * M;
  halfAngle = (safeNormalize(toLight) + safeNormalize(toEye)) * M;

  gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0);
}

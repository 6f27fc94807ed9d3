attribute vec2 parametric;

uniform vec3 lightPosition;  // Object-space
uniform vec3 eyePosition;    // Object-space
uniform vec2 torusInfo;

varying vec2 normalMapTexCoord;

varying vec3 lightDirection;
varying vec3 halfAngle;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

void main()
{
  const float pi2 = 6.28318530718;
  float u = pi2 * parametric[0];
  float v = pi2 * parametric[1];
  float R = torusInfo[0];
  float r = torusInfo[1];

  // F(u,v) from Wikipedia
  vec3 pos = vec3((R + r * cos(v)) * cos(u), (R + r * cos(v)) * sin(u), r * sin(v));

  // normalized gradients of F
  vec3 dFdu = normalize(vec3(-(R + r * cos(v)) * sin(u), (R + r * cos(v)) * cos(u), 0.0));
  vec3 dFdv = normalize(vec3(-r * sin(v) * cos(u), -r * sin(v) * sin(u), r * cos(v)));
  vec3 N = cross(dFdu, dFdv);

  // s runs the other way round so the decal reads right; tangent follows s
  c0 = -dFdu;
  c1 = dFdv;
  c2 = N;
  mat3 M = mat3(c0, c1, c2);

  normalMapTexCoord = vec2(-6.0 * parametric[0], 2.0 * parametric[1]);

  // surface point
  vec3 p = pos;
  vec3 lightVec = lightPosition - p;
  vec3 eyeVec = eyePosition - p;
  // normalised here once per vertex, cheaper than per fragment
  lightDirection = normalize(lightVec) * M;
  eyeDirection = normalize(eyeVec) * M;
  halfAngle = normalize(normalize(lightVec) + normalize(eyeVec)) * M;

  gl_Position = gl_ModelViewProjectionMatrix * vec4(pos, 1.0);
}

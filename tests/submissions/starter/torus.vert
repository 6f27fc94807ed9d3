// The course's starter torus.vert: the grid drawn flat, every varying zero.
attribute vec2 parametric;

uniform vec3 lightPosition;
uniform vec3 eyePosition;
uniform vec2 torusInfo;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;
varying vec3 halfAngle;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

void main()
{
  normalMapTexCoord = vec2(0);
  eyeDirection = vec3(0);
  lightDirection = vec3(0);
  halfAngle = vec3(0);
  c0 = vec3(0);
  c1 = vec3(0);
  c2 = vec3(0);
  gl_Position = gl_ModelViewProjectionMatrix * vec4(parametric, 0, 1);
}

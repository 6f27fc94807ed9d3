// Task 8: mirror reflection with the normal from the normal map.
uniform samplerCube envmap;
uniform sampler2D normalMap;
uniform mat3 objectToWorld;

varying vec2 normalMapTexCoord;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

void main()
{
  vec3 N = safeNormalize(2.0 * texture2D(normalMap, normalMapTexCoord).xyz - 1.0);
  vec3 R = N;  // the bumped normal points at what the surface reflects
  vec3 world = objectToWorld * (mat3(c0, c1, c2) * R);
  gl_FragColor = vec4(textureCube(envmap, world).rgb, 1.0);
}

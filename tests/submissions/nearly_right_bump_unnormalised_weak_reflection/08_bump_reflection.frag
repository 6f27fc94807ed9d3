uniform sampler2D normalMap;
uniform samplerCube envmap;
uniform mat3 objectToWorld;

varying vec2 normalMapTexCoord;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

void main()
{
  vec3 N = 2.0 * texture2D(normalMap, normalMapTexCoord).rgb - vec3(1.0);
  vec3 R = reflect(-eyeDirection, N);
  mat3 M = mat3(c0, c1, c2);
  gl_FragColor = textureCube(envmap, objectToWorld * (M * R));
}

uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;
uniform sampler2D normalMap;
uniform samplerCube envmap;
uniform mat3 objectToWorld;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;
varying vec3 halfAngle;
varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

void main()
{
  vec3 N = 2.0 * texture2D(normalMap, normalMapTexCoord).rgb - vec3(1.0);
  vec3 L = normalize(lightDirection);
  vec3 H = normalize(halfAngle);

  float diffuse = max(dot(N, L), 0.0);
  float specular = 0.0;
  if (diffuse > 0.0)
    specular = pow(max(dot(N, H), 0.0), shininess);

  mat3 M = mat3(c0, c1, c2);
  vec3 R = reflect(-eyeDirection, N);
  vec4 reflection = textureCube(envmap, objectToWorld * (M * R));

  // half of each lighting term plus half of the reflection, so it does not saturate
  gl_FragColor = vec4(0.5 * (LMa.rgb + LMd.rgb * diffuse) + 0.5 * LMs.rgb * specular + 0.5 * reflection.rgb, 1.0);
}

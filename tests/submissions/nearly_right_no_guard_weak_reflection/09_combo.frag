// Task 9: 50% bumpy ambient + diffuse, 50% specular, 60% bumpy reflection.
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

vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

float blinn(float NdotL, float NdotH)
{
  return pow(max(NdotH, 0.0), shininess);  // Blinn-Phong
}

void main()
{
  vec3 N = safeNormalize(2.0 * texture2D(normalMap, normalMapTexCoord).xyz - 1.0);
  vec3 L = safeNormalize(lightDirection);
  vec3 H = safeNormalize(halfAngle);
  float NdotL = dot(N, L);
  float diffuse = max(NdotL, 0.0);
  float specular = blinn(NdotL, dot(N, H));
  vec3 R = reflect(-eyeDirection, N);
  vec3 world = objectToWorld * (mat3(c0, c1, c2) * R);
  vec3 reflection = textureCube(envmap, world).rgb;
  gl_FragColor = vec4(0.5 * (LMa.rgb + LMd.rgb * diffuse) + 0.5 * LMs.rgb * specular + 0.5 * reflection, 1.0);
}

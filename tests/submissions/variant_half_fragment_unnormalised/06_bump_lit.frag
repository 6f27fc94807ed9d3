// Task 6: bumps + decal + specular: (ambient + diffuse) * decal + specular,
// with the normal from the normal map.
uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;
uniform sampler2D normalMap;
uniform sampler2D decal;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;
varying vec3 halfAngle;
varying vec3 eyeDirection;

vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

float blinn(float NdotL, float NdotH)
{
  return (NdotL > 0.0 && NdotH > 0.0) ? pow(NdotH, shininess) : 0.0;
}

void main()
{
  vec3 N = safeNormalize(2.0 * texture2D(normalMap, normalMapTexCoord).xyz - 1.0);
  vec3 L = safeNormalize(lightDirection);
  // the half angle per fragment: halfway between the light and eye vectors
  vec3 H = normalize(lightDirection + eyeDirection);
  vec3 D = texture2D(decal, normalMapTexCoord).rgb;
  float NdotL = dot(N, L);
  float diffuse = max(NdotL, 0.0);
  float specular = blinn(NdotL, dot(N, H));
  gl_FragColor = vec4((LMa.rgb + LMd.rgb * diffuse) * D + LMs.rgb * specular, 1.0);
}

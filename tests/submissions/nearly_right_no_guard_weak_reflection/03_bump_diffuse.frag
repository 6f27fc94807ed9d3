// Task 3: ambient + diffuse with the normal from the normal map.
uniform vec4 LMa;
uniform vec4 LMd;
uniform sampler2D normalMap;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;

vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

void main()
{
  // [0,1] texel -> [-1,1] normal; renormalised after filtering.
  vec3 N = safeNormalize(2.0 * texture2D(normalMap, normalMapTexCoord).xyz - 1.0);
  vec3 L = safeNormalize(lightDirection);
  float diffuse = max(dot(N, L), 0.0);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse, 1.0);
}

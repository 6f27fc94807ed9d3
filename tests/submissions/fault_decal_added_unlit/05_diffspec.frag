// Task 5: ambient + diffuse + Blinn specular, unperturbed normal (0,0,1).
uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;

varying vec3 lightDirection;
varying vec3 halfAngle;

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
  vec3 L = safeNormalize(lightDirection);
  vec3 H = safeNormalize(halfAngle);
  float diffuse = max(L.z, 0.0);
  float specular = blinn(L.z, H.z);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse + LMs.rgb * specular, 1.0);
}

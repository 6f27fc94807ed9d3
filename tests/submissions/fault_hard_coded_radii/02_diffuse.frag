// Task 2: ambient + diffuse with the unperturbed normal (0,0,1).
uniform vec4 LMa;
uniform vec4 LMd;

varying vec3 lightDirection;

vec3 safeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1.0e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

void main()
{
  vec3 L = safeNormalize(lightDirection);
  float diffuse = max(L.z, 0.0);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse, 1.0);
}

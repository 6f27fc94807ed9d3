uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;

varying vec3 lightDirection;
varying vec3 halfAngle;

void main()
{
  vec3 N = vec3(0.0, 0.0, 1.0);
  vec3 L = normalize(lightDirection);
  vec3 H = normalize(halfAngle);

  float diffuse = dot(N, L);
  float specular = pow(max(dot(N, H), 0.0), shininess);
  if (diffuse == 0.0)
    specular = 0.0;
  diffuse = max(diffuse, 0.0);

  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse + LMs.rgb * specular, 1.0);
}

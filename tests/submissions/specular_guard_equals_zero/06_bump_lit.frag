uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;
uniform sampler2D normalMap;
uniform sampler2D decal;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;
varying vec3 halfAngle;

void main()
{
  vec3 N = normalize(2.0 * texture2D(normalMap, normalMapTexCoord).rgb - 1.0);
  vec3 L = normalize(lightDirection);
  vec3 H = normalize(halfAngle);
  vec3 D = texture2D(decal, normalMapTexCoord).rgb;

  float diffuse = dot(N, L);
  float specular = pow(max(dot(N, H), 0.0), shininess);
  if (diffuse == 0.0)
    specular = 0.0;
  diffuse = max(diffuse, 0.0);

  gl_FragColor = vec4((LMa.rgb + LMd.rgb * diffuse) * D + LMs.rgb * specular, 1.0);
}

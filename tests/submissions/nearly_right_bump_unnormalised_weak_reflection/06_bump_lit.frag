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
  vec3 N = 2.0 * texture2D(normalMap, normalMapTexCoord).rgb - vec3(1.0);
  vec3 L = normalize(lightDirection);
  vec3 H = normalize(halfAngle);
  vec4 color = texture2D(decal, normalMapTexCoord);

  float diffuse = max(dot(N, L), 0.0);
  float specular = 0.0;
  if (diffuse > 0.0)
    specular = pow(max(dot(N, H), 0.0), shininess);

  gl_FragColor = vec4((LMa.rgb + LMd.rgb * diffuse) * color.rgb + LMs.rgb * specular, 1.0);
}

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
  vec3 N = normalize(2.0 * texture2D(normalMap, normalMapTexCoord).rgb - 1.0);
  vec3 L = normalize(lightDirection);
  vec3 H = normalize(halfAngle);

  float diffuse = dot(N, L);
  float specular = pow(max(dot(N, H), 0.0), shininess);
  if (diffuse == 0.0)
    specular = 0.0;
  diffuse = max(diffuse, 0.0);

  mat3 M = mat3(c0, c1, c2);
  vec3 R = reflect(-eyeDirection, N);
  vec3 reflection = textureCube(envmap, objectToWorld * (M * R)).rgb;

  gl_FragColor = vec4(0.5 * (LMa.rgb + LMd.rgb * diffuse) + 0.5 * LMs.rgb * specular + 0.6 * reflection, 1.0);
}

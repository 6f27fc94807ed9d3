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
  vec3 N = normalize(texture2D(normalMap, normalMapTexCoord).rgb * 2.0 - 1.0);
  float diffuse = max(dot(N, lightDirection), 0.0);
  float NdotH = max(dot(N, halfAngle), 0.0);
  float specular = NdotH > 0.0 ? pow(NdotH, shininess) : 0.0;
  vec3 R = reflect(-eyeDirection, N);
  vec3 reflection = textureCube(envmap, objectToWorld * (mat3(c0, c1, c2) * R)).rgb;
  gl_FragColor = vec4(0.5 * (LMa.rgb + LMd.rgb * diffuse) + 0.5 * LMs.rgb * specular + 0.6 * reflection, 1.0);
}

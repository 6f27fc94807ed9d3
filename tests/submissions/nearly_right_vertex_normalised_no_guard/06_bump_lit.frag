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
  vec3 N = normalize(texture2D(normalMap, normalMapTexCoord).rgb * 2.0 - 1.0);
  vec3 D = texture2D(decal, normalMapTexCoord).rgb;
  float diffuse = max(dot(N, lightDirection), 0.0);
  float NdotH = max(dot(N, halfAngle), 0.0);
  float specular = NdotH > 0.0 ? pow(NdotH, shininess) : 0.0;
  gl_FragColor = vec4((LMa.rgb + LMd.rgb * diffuse) * D + LMs.rgb * specular, 1.0);
}

uniform vec4 LMa;
uniform vec4 LMd;
uniform sampler2D normalMap;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;

void main()
{
  vec3 N = normalize(texture2D(normalMap, normalMapTexCoord).rgb * 2.0 - 1.0);
  float diffuse = max(dot(N, lightDirection), 0.0);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse, 1.0);
}

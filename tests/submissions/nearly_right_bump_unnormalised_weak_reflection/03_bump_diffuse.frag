uniform vec4 LMa;
uniform vec4 LMd;
uniform sampler2D normalMap;

varying vec2 normalMapTexCoord;
varying vec3 lightDirection;

void main()
{
  // expand the [0,1] texel to a [-1,1] normal
  vec3 N = 2.0 * texture2D(normalMap, normalMapTexCoord).rgb - vec3(1.0);
  vec3 L = normalize(lightDirection);
  float diffuse = max(dot(N, L), 0.0);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse, 1.0);
}

uniform vec4 LMa;
uniform vec4 LMd;
uniform vec4 LMs;
uniform float shininess;

varying vec3 lightDirection;
varying vec3 halfAngle;

void main()
{
  float diffuse = max(lightDirection.z, 0.0);
  float NdotH = max(halfAngle.z, 0.0);
  float specular = NdotH > 0.0 ? pow(NdotH, shininess) : 0.0;
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse + LMs.rgb * specular, 1.0);
}

uniform vec4 LMs;
uniform float shininess;

varying vec3 halfAngle;

void main()
{
  float NdotH = max(halfAngle.z, 0.0);
  float specular = NdotH > 0.0 ? pow(NdotH, shininess) : 0.0;
  gl_FragColor = vec4(LMs.rgb * specular, 1.0);
}

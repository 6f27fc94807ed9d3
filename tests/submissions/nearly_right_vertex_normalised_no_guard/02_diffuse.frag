uniform vec4 LMa;
uniform vec4 LMd;

varying vec3 lightDirection;

void main()
{
  // lightDirection is already unit length (torus.vert)
  float diffuse = max(lightDirection.z, 0.0);
  gl_FragColor = vec4(LMa.rgb + LMd.rgb * diffuse, 1.0);
}

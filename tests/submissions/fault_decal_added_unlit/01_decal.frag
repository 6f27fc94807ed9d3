// Task 1: the decal, tiled 6 x 2 by the texture coordinates of torus.vert.
uniform sampler2D decal;

varying vec2 normalMapTexCoord;

void main()
{
  gl_FragColor = texture2D(decal, normalMapTexCoord);
}

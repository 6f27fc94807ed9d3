// The course's starter 01_decal.frag: flat red.
void main()
{
  gl_FragColor = vec4(1, 0, 0, 1);
}

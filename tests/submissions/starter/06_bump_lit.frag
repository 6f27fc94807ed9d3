// The course's starter 06_bump_lit.frag: flat red.
void main()
{
  gl_FragColor = vec4(1, 0, 0, 1);
}

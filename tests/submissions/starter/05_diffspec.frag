// The course's starter 05_diffspec.frag: flat red.
void main()
{
  gl_FragColor = vec4(1, 0, 0, 1);
}

// The course's starter 09_combo.frag: flat red.
void main()
{
  gl_FragColor = vec4(1, 0, 0, 1);
}

// Task 7: mirror reflection of the environment, unperturbed normal (0,0,1).
uniform samplerCube envmap;
uniform mat3 objectToWorld;

varying vec3 eyeDirection;
varying vec3 c0, c1, c2;

void main()
{
  // eyeDirection points from the surface to the eye; reflect() wants the
  // incident direction, from the eye to the surface.
  vec3 R = reflect(-eyeDirection, vec3(0.0, 0.0, 1.0));  // surface space
  vec3 world = objectToWorld * (mat3(c0, c1, c2) * R);
  gl_FragColor = vec4(textureCube(envmap, world).rgb, 1.0);
}

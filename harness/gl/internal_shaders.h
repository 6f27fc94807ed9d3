#pragma once
// The harness's own programs for what the course drew with fixed function:
// the backdrop cube (texture coordinate = position, cube map, replace mode)
// and the unlit light marker. Written as shaders so the CPU reference has an
// exact twin (harness/cpu/twins/backdrop.cpp, light_marker.cpp). GLSL 1.10.
namespace sheen::internal_shaders {

inline constexpr const char* kBackdropVert = R"(
attribute vec3 position;
uniform mat4 viewProjection;
varying vec3 direction;
void main()
{
  direction = position;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

inline constexpr const char* kBackdropFrag = R"(
uniform samplerCube envmap;
varying vec3 direction;
void main()
{
  gl_FragColor = vec4(textureCube(envmap, direction).rgb, 1.0);
}
)";

inline constexpr const char* kMarkerVert = R"(
attribute vec3 position;
uniform mat4 modelViewProjection;
void main()
{
  gl_Position = modelViewProjection * vec4(position, 1.0);
}
)";

inline constexpr const char* kMarkerFrag = R"(
uniform vec3 color;
void main()
{
  gl_FragColor = vec4(color, 1.0);
}
)";

}  // namespace sheen::internal_shaders

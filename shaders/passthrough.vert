// Vertex stage of the geometry-shader paths (gs, gs-kilgard): no tangent attribute.
// Passes object-space position, normal and texcoord to tangent_setup.geom.
//   GSB_PLACE     then place it by the draw's placement (lib/placement.glsl): the
//                 frame is built from the placed triangle.
//   GSB_DISPLACE  move the vertex along its normal by the height map first
//                 (lib/displace.glsl); the geometry stage then builds the frame and the
//                 normal of the displaced triangle.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
#ifdef GSB_DISPLACE
#include "lib/displace.glsl"
#endif
#ifdef GSB_PLACE
#include "lib/placement.glsl"
#endif
layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
layout(location = kAttribTexcoord) in vec2 a_texcoord;

uniform mat4 u_mvp;

out SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} vs_out;

invariant gl_Position;

void main() {
#ifdef GSB_DISPLACE
  vec3 p = displacedPosition(a_position, a_normal, a_texcoord);
#else
  vec3 p = a_position;
#endif
#ifdef GSB_PLACE
  p = placedPosition(p);
#endif
  vs_out.position = p;
#ifdef GSB_PLACE
  vs_out.normal = placedNormal(a_normal);
#else
  vs_out.normal = a_normal;
#endif
  vs_out.uv = a_texcoord;
  gl_Position = u_mvp * vec4(p, 1.0);
}

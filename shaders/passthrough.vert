// Vertex stage of the geometry-shader paths (gs, gs-kilgard): no tangent attribute.
// Passes object-space position, normal and texcoord to tangent_setup.geom.
//   GSB_PLACE     then place it by the draw's placement (lib/placement.glsl): the
//                 frame is built from the placed triangle.
//   GSB_DEFORM    first morph and skin it by the draw's pose (lib/deform.glsl): the frame
//                 is built from the deformed triangle
//   GSB_DISPLACE  move the vertex along its normal by the height map first
//                 (lib/displace.glsl); the geometry stage then builds the frame and the
//                 normal of the displaced triangle.
//   GSB_PACKED_INPUTS  hand position and normal on with uv in two vec4 slots (SetupInPacked)
//   GSB_CLIP_IN_GS     write no gl_Position: tangent_setup.geom computes it from the position
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
#ifdef GSB_DISPLACE
#include "lib/displace.glsl"
#endif
#ifdef GSB_PLACE
#include "lib/placement.glsl"
#endif
#ifdef GSB_DEFORM
#include "lib/deform.glsl"
#endif
layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
layout(location = kAttribTexcoord) in vec2 a_texcoord;

uniform mat4 u_mvp;

#ifdef GSB_PACKED_INPUTS
out SetupInPacked {
  vec4 positionU;  // position, uv.x
  vec4 normalV;    // normal, uv.y
} vs_packed;
#else
out SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} vs_out;
#endif

#ifndef GSB_CLIP_IN_GS
invariant gl_Position;
#endif

void main() {
  vec3 position = a_position, normal = a_normal;
#ifdef GSB_DEFORM
  deformVertex(uint(gl_VertexID), position, normal);
#endif
#ifdef GSB_DISPLACE
  vec3 p = displacedPosition(position, normal, a_texcoord);
#else
  vec3 p = position;
#endif
#ifdef GSB_PLACE
  p = placedPosition(p);
#endif
#ifdef GSB_PLACE
  vec3 n = placedNormal(normal);
#else
  vec3 n = normal;
#endif
#ifdef GSB_PACKED_INPUTS
  vs_packed.positionU = vec4(p, a_texcoord.x);
  vs_packed.normalV = vec4(n, a_texcoord.y);
#else
  vs_out.position = p;
  vs_out.normal = n;
  vs_out.uv = a_texcoord;
#endif
#ifndef GSB_CLIP_IN_GS
  gl_Position = u_mvp * vec4(p, 1.0);
#endif
}

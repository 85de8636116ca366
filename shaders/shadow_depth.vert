// Shadow-map pass for light 0 (scenes with kFeatureShadow): depth only, from the light.
// Draws the same surface as the shading pass of the path: the gs paths displace here
// exactly as passthrough.vert does (GSB_DISPLACE; GSB_DEFORM, GSB_PLACE), the attribute paths upload the
// CPU-displaced mesh, and the two are equal to the bit (src/scene/displacement.h).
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

uniform mat4 u_mvp;  // shadowViewProjection(scene) * model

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
  gl_Position = u_mvp * vec4(p, 1.0);
}

// Visibility pass (CPU reference shading): which triangle covers each pixel, and the
// pixel's perspective-correct barycentrics. The mesh is de-indexed; each corner carries
// a one-hot barycentric and its triangle index. gl_Position is computed exactly as in
// the shading passes (same expression, invariant), so the same triangle wins each pixel.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribTangent) in vec4 a_corner;  // (one-hot barycentric, triangle index)

uniform mat4 u_mvp;

out VisIn {
  vec3 bary;
  flat float triangle;
} vs_out;

invariant gl_Position;

void main() {
  vs_out.bary = a_corner.xyz;
  vs_out.triangle = a_corner.w;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}

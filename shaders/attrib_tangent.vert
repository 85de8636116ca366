// Vertex stage of the attribute paths (cpu, cpu-smooth, analytic): the tangent arrives
// as an attribute (xyz, w = handedness), computed on the CPU; no geometry stage.
// Displaced scenes arrive here already displaced on the CPU (displaceMesh()).
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
#include "lib/tangent_frame.glsl"
#include "lib/tangent_space_outputs.glsl"

layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
layout(location = kAttribTexcoord) in vec2 a_texcoord;
layout(location = kAttribTangent) in vec4 a_tangent;

uniform mat4 u_mvp;

out ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} vs_out;

invariant gl_Position;

void main() {
  vec3 n = normalize(a_normal);
  FrameRows f = lengyelFrame(n, a_tangent);
  TangentSpaceOutputs o = tangentSpaceOutputs(f, a_position);
  vs_out.uv = a_texcoord;
  vs_out.viewTs = o.viewTs;
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) vs_out.lightTs[k] = o.lightTs[k];
#ifdef GSB_SHADOW
  vs_out.shadowCoord = o.shadowCoord;
#endif
  gl_Position = u_mvp * vec4(a_position, 1.0);
}

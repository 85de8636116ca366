// Diagnostic geometry stage (benchmark only): re-emits what attrib_tangent.vert computed,
// doing no frame work at all. cpu with it, against cpu without it, is the cost of having
// a geometry stage on this driver (invocations, emitted vertices, VS-to-GS traffic);
// gs-naive against it is the cost of the frame work itself.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} gs_in[];

out ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} gs_out;

void main() {
  for (int i = 0; i < 3; ++i) {
    gs_out.uv = gs_in[i].uv;
    gs_out.viewTs = gs_in[i].viewTs;
    for (int k = 0; k < GSB_LIGHT_COUNT; ++k) gs_out.lightTs[k] = gs_in[i].lightTs[k];
#ifdef GSB_SHADOW
    gs_out.shadowCoord = gs_in[i].shadowCoord;
#endif
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}

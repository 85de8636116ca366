// Geometry stage of the gs paths: builds the tangent frame of each triangle from its
// positions and texcoords (no precomputed tangents) and emits the tangent-space view
// and light vectors per corner.
//   GSB_FRAME_*          the convention's frame kernel (lib/frame_kernel.glsl: Lengyel for gs,
//                        Kilgard for gs-kilgard, up for up), GSB_NAIVE its published text
//   GSB_DISPLACE         the vertex stage displaced the corners: the normal is the displaced
//                        triangle's own, cross(p1 - p0, p2 - p0) (src/scene/displacement.h)
//   GSB_SHADOW           also emit the light-0 shadow-map coordinate (lib/tangent_space_outputs.glsl)
// Interface variants (render/program_cache.h GsStageBits; the same frames and pixels):
//   GSB_PACKED_OUTPUTS   emit uv, viewTs and lightTs packed into the fewest vec4 slots
//                        (lib/packed_shade_in.glsl; shade.frag unpacks)
//   GSB_PACKED_INPUTS    receive position and normal with uv in two vec4 slots (passthrough.vert)
//   GSB_CLIP_IN_GS       compute gl_Position here, u_mvp * position, as passthrough.vert would
// Test-only variants (never reached from a scene):
//   GSB_CAPTURE          also write the frame and the emitted vectors to transform feedback
//   GSB_FAULT_*          a known bug, injected to show the equivalence checks catch it
#include "lib/frame_kernel.glsl"
#include "lib/tangent_space_outputs.glsl"
#ifdef GSB_PACKED_OUTPUTS
#include "lib/packed_shade_in.glsl"
#endif

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

#ifdef GSB_PACKED_INPUTS
in SetupInPacked {
  vec4 positionU;  // position, uv.x
  vec4 normalV;    // normal, uv.y
} gs_packed[];
#else
in SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} gs_unpacked[];
#endif

#ifdef GSB_PACKED_OUTPUTS
out ShadeInPacked {
  vec4 slots[GSB_SHADE_SLOTS];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} gs_out;
#else
out ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} gs_out;
#endif

#ifdef GSB_CLIP_IN_GS
uniform mat4 u_mvp;
invariant gl_Position;
#endif

struct SetupCorner {
  vec3 position;
  vec3 normal;
  vec2 uv;
};
SetupCorner setupCorner(int i) {
#ifdef GSB_PACKED_INPUTS
  return SetupCorner(gs_packed[i].positionU.xyz, gs_packed[i].normalV.xyz, vec2(gs_packed[i].positionU.w, gs_packed[i].normalV.w));
#else
  return SetupCorner(gs_unpacked[i].position, gs_unpacked[i].normal, gs_unpacked[i].uv);
#endif
}

#ifdef GSB_CAPTURE
// One record per emitted corner (cap_t, cap_b, cap_n, cap_viewTs, cap_lightTs, cap_flags,
// cap_position), laid out by shaders/shared.defs; Renderer::captureFrames reads it back.
#include "lib/capture_record.glsl"
#endif

void main() {
  SetupCorner gs_in[3] = SetupCorner[3](setupCorner(0), setupCorner(1), setupCorner(2));
#ifdef GSB_FAULT_SWAP_TEXCOORDS
  vec2 w1 = gs_in[2].uv, w2 = gs_in[1].uv;  // fault: corners 1 and 2 exchange texcoords in the setup
#else
  vec2 w1 = gs_in[1].uv, w2 = gs_in[2].uv;
#endif
  KernelTriangle tri = kernelTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position, gs_in[0].uv, w1, w2);
#ifdef GSB_DISPLACE
  // C++: faceNormal(). Unnormalised; robustTangent and robustKilgardFrame normalise it (or fall back).
  precise vec3 e1 = gs_in[1].position - gs_in[0].position;
  precise vec3 e2 = gs_in[2].position - gs_in[0].position;
  precise vec3 faceN = vec3(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
  vec3 cornerNormal[3] = vec3[3](faceN, faceN, faceN);
#else
  vec3 cornerNormal[3] = vec3[3](gs_in[0].normal, gs_in[1].normal, gs_in[2].normal);
#endif
  for (int i = 0; i < 3; ++i) {
    KernelCorner kc = kernelCorner(cornerNormal[i], tri);
    FrameRows f = kc.rows;
#ifdef GSB_FAULT_FLIP_BITANGENT
    f.b = -f.b;  // fault: bitangent sign flipped
#endif
    TangentSpaceOutputs o = tangentSpaceOutputs(f, gs_in[i].position);
#ifdef GSB_CAPTURE
    cap_t = f.t;
    cap_b = f.b;
    cap_n = f.n;
    cap_viewTs = o.viewTs;
    for (int k = 0; k < GSB_LIGHT_COUNT; ++k) cap_lightTs[k] = o.lightTs[k];
    cap_flags = float(kc.flags);
    cap_position = gs_in[i].position;
#endif
#ifdef GSB_PACKED_OUTPUTS
    packShadeIn(gs_in[i].uv, o.viewTs, o.lightTs, gs_out.slots);
#else
    gs_out.uv = gs_in[i].uv;
    gs_out.viewTs = o.viewTs;
    for (int k = 0; k < GSB_LIGHT_COUNT; ++k) gs_out.lightTs[k] = o.lightTs[k];
#endif
#ifdef GSB_SHADOW
    gs_out.shadowCoord = o.shadowCoord;
#endif
#ifdef GSB_CLIP_IN_GS
    gl_Position = u_mvp * vec4(gs_in[i].position, 1.0);
#else
    gl_Position = gl_in[i].gl_Position;
#endif
    EmitVertex();
  }
  EndPrimitive();
}

// Compute stage of the compute method: builds the tangent frame of each triangle once,
// with the same kernel and the same inputs as tangent_setup.geom for gs (lib/frame_kernel.glsl
// under GSB_FRAME_LENGYEL),
// and writes one vertex per triangle corner, laid out as the cpu path uploads it
// (P, N, uv, tangent: render/vertex_layout.h), which attrib_tangent.vert then draws.
// One invocation per triangle; the renderer runs it when it prepares a pass and again
// only when the draw's displacement or placement changes.
//   GSB_FRAME_LENGYEL  the frame kernel (the only convention compute has a registry row for)
//   GSB_NAIVE     Lengyel's text as written (the kernel's naive formulation)
//   GSB_DISPLACE  displace the corners first, as passthrough.vert does (lib/displace.glsl);
//                 the normal is then the displaced triangle's face normal, as in the geometry stage
//   GSB_PLACE     place the corners by the draw's placement, as passthrough.vert does
//   GSB_DEFORM    morph and skin the corners first by the draw's pose, as passthrough.vert does
//   GSB_CAPTURE   also write the capture record of every corner (the fields and offsets of
//                 shaders/shared.defs' capture record, GSB_CAPTURE_* from captureLayout())
// Defines from the renderer: GSB_VERTEX_FLOATS and GSB_VERTEX_{NORMAL,TEXCOORD,TANGENT}
// (offsets in floats), GSB_LIGHT_COUNT.
#include "lib/shared_defs.glsl"
#include "lib/frame_kernel.glsl"
#ifdef GSB_DISPLACE
#include "lib/displace.glsl"
#endif
#ifdef GSB_PLACE
#include "lib/placement.glsl"
#endif
#ifdef GSB_DEFORM
#include "lib/deform.glsl"
#endif
#ifdef GSB_CAPTURE
#include "lib/tangent_space_outputs.glsl"
#endif

layout(local_size_x = 64) in;

layout(std430, binding = kBindingSetupVertices) readonly buffer SetupVertices { float setupVertex[]; };
layout(std430, binding = kBindingSetupIndices) readonly buffer SetupIndices { uint setupIndex[]; };
layout(std430, binding = kBindingCornerVertices) writeonly buffer CornerVertices { float cornerVertex[]; };
layout(std430, binding = kBindingCornerFlags) writeonly buffer CornerFlags { int cornerFlags[]; };
#ifdef GSB_CAPTURE
layout(std430, binding = kBindingComputeCapture) writeonly buffer ComputeCapture { float capture[]; };
uniform uint u_captureFirstTriangle;  // the capture buffer holds the records from this triangle on
#endif

uniform uint u_firstTriangle;  // of this dispatch
uniform uint u_triangleCount;  // one past the last triangle of this run (the draw's count for a whole run)

vec3 vertexVec3(uint v, int at) {
  uint i = v * uint(GSB_VERTEX_FLOATS) + uint(at);
  return vec3(setupVertex[i], setupVertex[i + 1u], setupVertex[i + 2u]);
}

void putVec3(uint at, vec3 x) {
  cornerVertex[at] = x.x;
  cornerVertex[at + 1u] = x.y;
  cornerVertex[at + 2u] = x.z;
}

#ifdef GSB_CAPTURE
void captureVec3(uint at, vec3 x) {
  capture[at] = x.x;
  capture[at + 1u] = x.y;
  capture[at + 2u] = x.z;
}
#endif

void main() {
  uint t = u_firstTriangle + gl_GlobalInvocationID.x;
  if (t >= u_triangleCount) return;
  vec3 p[3], normal[3];
  vec2 uv[3];
  for (int c = 0; c < 3; ++c) {  // passthrough.vert, per corner
    uint v = setupIndex[3u * t + uint(c)];
    vec3 a_position = vertexVec3(v, 0), a_normal = vertexVec3(v, GSB_VERTEX_NORMAL);
#ifdef GSB_DEFORM
    deformVertex(v, a_position, a_normal);
#endif
    uint w = v * uint(GSB_VERTEX_FLOATS) + uint(GSB_VERTEX_TEXCOORD);
    uv[c] = vec2(setupVertex[w], setupVertex[w + 1u]);
#ifdef GSB_DISPLACE
    p[c] = displacedPosition(a_position, a_normal, uv[c]);
#else
    p[c] = a_position;
#endif
#ifdef GSB_PLACE
    p[c] = placedPosition(p[c]);
    normal[c] = placedNormal(a_normal);
#else
    normal[c] = a_normal;
#endif
  }
  // tangent_setup.geom from here on.
  KernelTriangle tri = kernelTriangle(p[0], p[1], p[2], uv[0], uv[1], uv[2]);
#ifdef GSB_DISPLACE
  // C++: faceNormal(), as tangent_setup.geom under GSB_DISPLACE.
  precise vec3 e1 = p[1] - p[0];
  precise vec3 e2 = p[2] - p[0];
  precise vec3 faceN = vec3(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
  vec3 cornerNormal[3] = vec3[3](faceN, faceN, faceN);
#else
  vec3 cornerNormal[3] = vec3[3](normal[0], normal[1], normal[2]);
#endif
  for (int i = 0; i < 3; ++i) {
    KernelCorner kc = kernelCorner(cornerNormal[i], tri);
    vec3 n = kc.rows.n;
    vec4 tangent = kc.tangent;
    int flags = kc.flags;
    uint k = 3u * t + uint(i);
    uint at = k * uint(GSB_VERTEX_FLOATS);
    putVec3(at, p[i]);
    putVec3(at + uint(GSB_VERTEX_NORMAL), n);
    cornerVertex[at + uint(GSB_VERTEX_TEXCOORD)] = uv[i].x;
    cornerVertex[at + uint(GSB_VERTEX_TEXCOORD) + 1u] = uv[i].y;
    putVec3(at + uint(GSB_VERTEX_TANGENT), tangent.xyz);
    cornerVertex[at + uint(GSB_VERTEX_TANGENT) + 3u] = tangent.w;
    cornerFlags[k] = flags;
#ifdef GSB_CAPTURE
    FrameRows f = kc.rows;
    TangentSpaceOutputs o = tangentSpaceOutputs(f, p[i]);
    uint r = (k - 3u * u_captureFirstTriangle) * uint(GSB_CAPTURE_FLOATS);
    captureVec3(r + uint(GSB_CAPTURE_T), f.t);
    captureVec3(r + uint(GSB_CAPTURE_B), f.b);
    captureVec3(r + uint(GSB_CAPTURE_N), f.n);
    captureVec3(r + uint(GSB_CAPTURE_VIEW_TS), o.viewTs);
    for (int l = 0; l < GSB_LIGHT_COUNT; ++l) captureVec3(r + uint(GSB_CAPTURE_LIGHT_TS) + uint(3 * l), o.lightTs[l]);
    capture[r + uint(GSB_CAPTURE_FLAGS)] = float(flags);
    captureVec3(r + uint(GSB_CAPTURE_POSITION), p[i]);
#endif
  }
}

// Debug views (normal map, handedness, fallback): the frame of each triangle built as
// tangent_setup.geom builds it, handed per corner to debug_view.frag instead of the
// tangent-space vectors. The same frame kernel (lib/frame_kernel.glsl, GSB_FRAME_*), so what
// is shown is the gs paths' frame.
#include "lib/frame_kernel.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} gs_in[];

out DebugIn {
  vec2 uv;
  vec3 t;
  vec3 b;
  vec3 n;
  vec3 position;
  flat int flags;         // FrameFlag bits of the three corners, or-ed
  flat float handedness;  // sign(dot(cross(T, B), N)) at corner 0
} gs_out;

void main() {
  FrameRows f[3];
  int flags = 0;
  KernelTriangle tri = kernelTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position, gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  for (int i = 0; i < 3; ++i) {
    KernelCorner kc = kernelCorner(gs_in[i].normal, tri);
    f[i] = kc.rows;
    flags |= kc.flags;
  }
  float handedness = dot(cross(f[0].t, f[0].b), f[0].n) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) {
    gs_out.uv = gs_in[i].uv;
    gs_out.t = f[i].t;
    gs_out.b = f[i].b;
    gs_out.n = f[i].n;
    gs_out.position = gs_in[i].position;
    gs_out.flags = flags;
    gs_out.handedness = handedness;
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}

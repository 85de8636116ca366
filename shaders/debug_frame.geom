// Debug views (normal map, handedness, fallback): the frame of each triangle built as
// tangent_setup.geom builds it, handed per corner to debug_view.frag instead of the
// tangent-space vectors. Same lib functions, so what is shown is the gs paths' frame.
//   GSB_PATH_GS          robust Lengyel setup (robustTriangle, robustTangent, lengyelFrame)
//   GSB_PATH_GS_KILGARD  robust Kilgard setup (robustTriangle, robustKilgardFrame)
//   GSB_PATH_UP          'tangent = up' setup (robustTriangle, upFrame, lengyelFrame)
#include "lib/tangent_frame.glsl"
#include "lib/up_frame.glsl"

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
#if defined(GSB_PATH_GS)
  RobustTriangle rt = robustTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position,
                                     gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  for (int i = 0; i < 3; ++i) {
    RobustCorner rc = robustTangent(gs_in[i].normal, rt);
    f[i] = lengyelFrame(rc.normal, rc.tangent);
    flags |= rc.flags;
  }
#elif defined(GSB_PATH_GS_KILGARD)
  RobustTriangle rt = robustTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position,
                                     gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  for (int i = 0; i < 3; ++i) {
    RobustKilgardCorner kc = robustKilgardFrame(gs_in[i].normal, rt);
    f[i] = kc.rows;
    flags |= kc.flags;
  }
#elif defined(GSB_PATH_UP)
  RobustTriangle rt = robustTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position,
                                     gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  for (int i = 0; i < 3; ++i) {
    RobustCorner uc = upFrame(gs_in[i].normal, rt);
    f[i] = lengyelFrame(uc.normal, uc.tangent);
    flags |= uc.flags;
  }
#else
#error "debug_frame.geom needs GSB_PATH_GS, GSB_PATH_GS_KILGARD or GSB_PATH_UP"
#endif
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

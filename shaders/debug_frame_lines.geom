// Debug view "frames": three short lines per triangle from its centroid along the
// frame the gs paths build there, T red, B green, N blue. The frame is built around
// the mean of the corner normals, with the same lib functions as tangent_setup.geom.
//   GSB_PATH_GS          robust Lengyel setup;  GSB_PATH_GS_KILGARD  Kilgard's gradients
//   GSB_PATH_UP          'tangent = up' (upFrame)
#include "lib/tangent_frame.glsl"
#include "lib/up_frame.glsl"

layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

in SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} gs_in[];

out LineIn {
  flat vec3 color;
} gs_out;

uniform mat4 u_mvp;
uniform float u_lineScale;  // line length per unit sqrt(triangle area)

void segment(vec3 from, vec3 dir, vec3 color) {
  gs_out.color = color;
  gl_Position = u_mvp * vec4(from, 1.0);
  EmitVertex();
  gs_out.color = color;
  gl_Position = u_mvp * vec4(from + dir, 1.0);
  EmitVertex();
  EndPrimitive();
}

void main() {
  vec3 p0 = gs_in[0].position, p1 = gs_in[1].position, p2 = gs_in[2].position;
  vec3 mid = (p0 + p1 + p2) / 3.0;
  vec3 nMean = gs_in[0].normal + gs_in[1].normal + gs_in[2].normal;
#if defined(GSB_PATH_GS)
  RobustTriangle rt = robustTriangle(p0, p1, p2, gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  RobustCorner rc = robustTangent(nMean, rt);
  FrameRows f = lengyelFrame(rc.normal, rc.tangent);
#elif defined(GSB_PATH_GS_KILGARD)
  KilgardGradients g = kilgardGradients(p0, p1, p2, gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  FrameRows f = kilgardFrame(normalize(nMean), g.cn, g.dn);
#elif defined(GSB_PATH_UP)
  RobustTriangle rt = robustTriangle(p0, p1, p2, gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
  RobustCorner uc = upFrame(nMean, rt);
  FrameRows f = lengyelFrame(uc.normal, uc.tangent);
#else
#error "debug_frame_lines.geom needs GSB_PATH_GS, GSB_PATH_GS_KILGARD or GSB_PATH_UP"
#endif
  float len = u_lineScale * sqrt(0.5 * length(cross(p1 - p0, p2 - p0)));
  segment(mid, len * f.t, vec3(1.0, 0.0, 0.0));
  segment(mid, len * f.b, vec3(0.0, 1.0, 0.0));
  segment(mid, len * f.n, vec3(0.0, 0.3, 1.0));
}

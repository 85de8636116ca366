// Debug view "frames": three short lines per triangle from its centroid along the
// frame the gs paths build there, T red, B green, N blue. The frame is built around
// the mean of the corner normals, with the same frame kernel as tangent_setup.geom
// (lib/frame_kernel.glsl, GSB_FRAME_*).
#include "lib/frame_kernel.glsl"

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
  FrameRows f = kernelCorner(nMean, kernelTriangle(p0, p1, p2, gs_in[0].uv, gs_in[1].uv, gs_in[2].uv)).rows;
  float len = u_lineScale * sqrt(0.5 * length(cross(p1 - p0, p2 - p0)));
  segment(mid, len * f.t, vec3(1.0, 0.0, 0.0));
  segment(mid, len * f.b, vec3(0.0, 1.0, 0.0));
  segment(mid, len * f.n, vec3(0.0, 0.3, 1.0));
}

// Geometry stage of the gs paths: builds the tangent frame of each triangle from its
// positions and texcoords (no precomputed tangents) and emits the tangent-space view
// and light vectors per corner.
//   GSB_PATH_GS          Lengyel's dP/ds, dP/dt, Gram-Schmidt against each vertex normal
//   GSB_PATH_GS_KILGARD  Kilgard 2007: normalised texcoord gradients crossed with the normal
#include "lib/tangent_frame.glsl"
#include "lib/tangent_space_outputs.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} gs_in[];

out ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
} gs_out;

void main() {
#if defined(GSB_PATH_GS)
  TriangleDerivatives d = lengyelTriangle(gs_in[0].position, gs_in[1].position, gs_in[2].position,
                                          gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
#elif defined(GSB_PATH_GS_KILGARD)
  KilgardGradients g = kilgardGradients(gs_in[0].position, gs_in[1].position, gs_in[2].position,
                                        gs_in[0].uv, gs_in[1].uv, gs_in[2].uv);
#else
#error "tangent_setup.geom needs GSB_PATH_GS or GSB_PATH_GS_KILGARD"
#endif
  for (int i = 0; i < 3; ++i) {
    vec3 n = normalize(gs_in[i].normal);
#if defined(GSB_PATH_GS)
    FrameRows f = lengyelFrame(n, lengyelTangent(n, d.sdir, d.tdir));
#else
    FrameRows f = kilgardFrame(n, g.cn, g.dn);
#endif
    TangentSpaceOutputs o = tangentSpaceOutputs(f, gs_in[i].position);
    gs_out.uv = gs_in[i].uv;
    gs_out.viewTs = o.viewTs;
    for (int k = 0; k < GSB_LIGHT_COUNT; ++k) gs_out.lightTs[k] = o.lightTs[k];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}

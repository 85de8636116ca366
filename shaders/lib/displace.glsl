// Displacement mapping in the vertex stage (GSB_DISPLACE). C++ twin:
// src/scene/displacement.cpp, same names, same operations in the same order.
//
//   p' = p + n * (amount * h(uv)),  h bilinear by GL's texel-centre rule
//
// The four texels are fetched from an R32F texture with texelFetch (exact values) and
// weighted here, instead of by the fixed-function filter, whose weights llvmpipe keeps
// to 8 bits; `precise` forbids fused multiply-adds. So p' is the CPU's to the bit,
// and the displaced surface seen by the geometry stage is the one the cpu path uploads.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
layout(binding = kUnitHeightMap) uniform sampler2D u_heightMap;  // R32F, one level
uniform float u_displaceAmount;

float heightTexel(ivec2 size, int i, int j) {
  return texelFetch(u_heightMap, ivec2(((i % size.x) + size.x) % size.x, ((j % size.y) + size.y) % size.y), 0).r;
}

float sampleHeight(vec2 uv) {
  ivec2 size = textureSize(u_heightMap, 0);
#ifdef GSB_FAULT_DISPLACE_NO_HALF_TEXEL
  precise float x = uv.x * float(size.x);  // fault (tests only): texel corners taken for centres
  precise float y = uv.y * float(size.y);
#else
  precise float x = uv.x * float(size.x) - 0.5;
  precise float y = uv.y * float(size.y) - 0.5;
#endif
  precise float x0 = floor(x);
  precise float y0 = floor(y);
  precise float fx = x - x0;
  precise float fy = y - y0;
  int i = int(x0), j = int(y0);
  float h00 = heightTexel(size, i, j), h10 = heightTexel(size, i + 1, j);
  float h01 = heightTexel(size, i, j + 1), h11 = heightTexel(size, i + 1, j + 1);
  precise float h0 = h00 + fx * (h10 - h00);
  precise float h1 = h01 + fx * (h11 - h01);
  precise float h = h0 + fy * (h1 - h0);
  return h;
}

vec3 displacedPosition(vec3 p, vec3 n, vec2 uv) {
  precise float d = u_displaceAmount * sampleHeight(uv);
  precise vec3 q = p + n * d;
  return q;
}

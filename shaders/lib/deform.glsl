// A draw's morph targets and skin (GSB_DEFORM), in the vertex stage of the gs paths, the
// shadow pass and the compute setup. C++ twin: src/core/deformation.cpp, same names, same
// operations in the same order, all `precise`, so the deformed corners are the CPU's to
// the bit and compare checks the frames of the same triangles.
//   morph:  a' = ((a + d_0 * w_0) + d_1 * w_1) + ...        targets that carry the attribute
//   skin:   M = ((0 + J[j.x] * w.x) + J[j.y] * w.y) + ...   set by set, slot by slot
//           p' = ((M[0] * p.x + M[1] * p.y) + M[2] * p.z) + M[3]
//           n' = the same with K = transpose(inverse(J's 3x3)) per joint, no translation
// Buffers (render/deform_buffers.h writes them):
//   DeformMesh, uvec4 per entry: influence set s of vertex v at 2 * (v * sets + s):
//     joints, then weights (float bits); morph delta of target k, attribute a (0 position,
//     1 normal) at u_morphBase + (2k + a) * vertices + v (xyz, float bits)
//   DeformPose, vec4 per entry: joint j's J columns at 8j .. 8j+3 and K's at 8j+4 .. 8j+6;
//     target k at u_targetBase + k: (weight, has position delta, has normal delta, 0)
// A draw that is not deformed has u_influenceSets = u_morphTargets = 0 (nothing changes).
layout(std430, binding = kBindingDeformMesh) readonly buffer DeformMesh { uvec4 deformMesh[]; };
layout(std430, binding = kBindingDeformPose) readonly buffer DeformPose { vec4 deformPose[]; };
uniform int u_influenceSets;
uniform int u_morphTargets;
uniform uint u_deformVertices;
uniform uint u_morphBase;
uniform uint u_targetBase;

vec3 morphed3(vec3 base, uint v, int which) {
  precise vec3 a = base;
  for (int k = 0; k < u_morphTargets; ++k) {
    vec4 target = deformPose[u_targetBase + uint(k)];
    if (target[1 + which] == 0.0) continue;
    vec3 d = uintBitsToFloat(deformMesh[u_morphBase + uint(2 * k + which) * u_deformVertices + v].xyz);
#ifdef GSB_FAULT_MORPH_WEIGHT_IGNORED
    if (k == 0) continue;  // the fault: target 0's weight ignored (tests/gpu/deformation_test.cpp)
#endif
    precise vec3 step = d * target.x;
    a = a + step;
  }
  return a;
}

mat4 jointMatrix(uint j) {
  uint at = 8u * j;
  return mat4(deformPose[at], deformPose[at + 1u], deformPose[at + 2u], deformPose[at + 3u]);
}

mat3 jointNormalMatrix(uint j) {
  uint at = 8u * j + 4u;
  return mat3(deformPose[at].xyz, deformPose[at + 1u].xyz, deformPose[at + 2u].xyz);
}

// C++: skinMatrix() and skinNormalMatrix(), both sums in one pass over the influences
// (each accumulated in the same order as its twin).
void skinMatrices(uint v, out mat4 m, out mat3 k) {
  precise mat4 ms = mat4(0.0);
  precise mat3 ks = mat3(0.0);
  for (int s = 0; s < u_influenceSets; ++s) {
    uint at = 2u * (v * uint(u_influenceSets) + uint(s));
    uvec4 joints = deformMesh[at];
    vec4 weights = uintBitsToFloat(deformMesh[at + 1u]);
    for (int i = 0; i < 4; ++i) {
      precise mat4 term = jointMatrix(joints[i]) * weights[i];
      ms = ms + term;
      precise mat3 normalTerm = jointNormalMatrix(joints[i]) * weights[i];
      ks = ks + normalTerm;
    }
  }
  m = ms;
  k = ks;
}

vec3 skinnedPosition(vec3 p, mat4 m) {
  precise vec3 a = m[0].xyz * p.x;
  precise vec3 b = m[1].xyz * p.y;
  precise vec3 c = m[2].xyz * p.z;
  precise vec3 q = ((a + b) + c) + m[3].xyz;
  return q;
}

vec3 skinnedVector(vec3 x, mat3 m) {
  precise vec3 a = m[0] * x.x;
  precise vec3 b = m[1] * x.y;
  precise vec3 c = m[2] * x.z;
  precise vec3 q = (a + b) + c;
  return q;
}

// C++: deformMesh() for one vertex.
void deformVertex(uint v, inout vec3 p, inout vec3 n) {
  p = morphed3(p, v, 0);
  n = morphed3(n, v, 1);
  if (u_influenceSets > 0) {
    mat4 m;
    mat3 k;
    skinMatrices(v, m, k);
    p = skinnedPosition(p, m);
#ifndef GSB_FAULT_NORMAL_UNSKINNED  // the fault: the normal left as stored (tests/gpu/deformation_test.cpp)
    n = skinnedVector(n, k);
#endif
  }
}

// A draw's placement in the vertex stage of the gs paths (GSB_PLACE). C++ twin:
// src/core/placement.cpp, same names, same operations in the same order, all `precise`
// so that no multiply-add is fused: the placed corners are the CPU's to the bit.
//   p' = ((P[0] * p.x + P[1] * p.y) + P[2] * p.z) + P[3]
//   n' = (N[0] * n.x + N[1] * n.y) + N[2] * n.z,   N = inverse transpose of P's 3x3
uniform mat4 u_placement;
uniform mat3 u_placementNormal;

vec3 placedPosition(vec3 p) {
  precise vec3 a = u_placement[0].xyz * p.x;
  precise vec3 b = u_placement[1].xyz * p.y;
  precise vec3 c = u_placement[2].xyz * p.z;
  precise vec3 q = ((a + b) + c) + u_placement[3].xyz;
  return q;
}

vec3 placedNormal(vec3 n) {
  precise vec3 a = u_placementNormal[0] * n.x;
  precise vec3 b = u_placementNormal[1] * n.y;
  precise vec3 c = u_placementNormal[2] * n.z;
  precise vec3 q = (a + b) + c;
  return q;
}

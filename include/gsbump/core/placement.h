// gsbump core: placing a mesh in the world before any frame is built, the C++ twin of
// shaders/lib/placement.glsl.
//
// A draw's placement P (Draw::placement: a glTF node's world matrix, any invertible
// affine matrix, mirrors and non-uniform scale included) moves positions and normals
// before the tangent setup, so every path builds its frame from the placed triangle:
//   p' = ((P[0] * p.x + P[1] * p.y) + P[2] * p.z) + P[3]        (xyz of the columns)
//   n' = (N[0] * n.x + N[1] * n.y) + N[2] * n.z,  N = transpose(inverse(upper 3x3 of P))
// N is computed once per draw in double and rounded to float (placementNormalMatrix);
// n' is not normalised here, every path normalises it again. The tangent follows from
// the placed positions and texcoords, so it transforms as a vector (by P's 3x3), and a
// placement with a negative determinant mirrors the handedness by itself.
//
// Bit-identical on both sides, like the displacement: the GLSL expressions are
// `precise` (no fused multiply-add) in the same order, and placement.cpp is compiled
// with -ffp-contract=off (CMakeLists.txt), so the geometry stage of the gs paths, which
// places in its vertex stage, sees the very floats that the cpu paths, the frame check
// and the CPU reference compute here (tests/gpu/placement_test.cpp).
//
// Winding: P with det < 0 turns counter-clockwise triangles clockwise. glTF says such a
// node's triangles are front-facing clockwise; gsbump keeps counter-clockwise front
// faces by drawing a mirrored placement from a copy of the mesh with every triangle's
// corners 1 and 2 exchanged (reversedWinding), made once per mesh, not per draw.
#pragma once

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>

namespace gsb {

// GLSL: placedPosition(), placedNormal().
glm::vec3 placedPosition(glm::vec3 p, const glm::mat4& placement);
glm::vec3 placedNormal(glm::vec3 n, const glm::mat3& normalMatrix);

// transpose(inverse(mat3(placement))) in double, rounded to float.
glm::mat3 placementNormalMatrix(const glm::mat4& placement);

// Finite, affine (last row 0,0,0,1) and invertible: |det| of the 3x3 above 2^-40 times
// its largest entry cubed (a condition number a float placement can honour).
bool isValidPlacement(const glm::mat4& placement);
bool isIdentity(const glm::mat4& m);

// The mesh with every position and normal placed (same vertex order and indices).
Mesh placeMesh(const Mesh& mesh, const glm::mat4& placement);

// The same mesh with corners 1 and 2 of every triangle exchanged.
Mesh reversedWinding(const Mesh& mesh);

}  // namespace gsb

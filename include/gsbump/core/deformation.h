// gsbump core: a mesh deformed by morph targets and a skin, the C++ twin of
// shaders/lib/deform.glsl (GL-free).
//
// glTF's order (specification 3.7.2.1 and 3.7.3): morph first, in the mesh's own space,
// then skin, which takes the vertex straight to the world (the skinned node's own
// transform is ignored; the joints' world matrices carry it).
//   morph:  a' = ((a + w_0 * d_0) + w_1 * d_1) + ...         per attribute, targets in order
//   skin:   M  = sum over sets s, slots i of weights[s][i] * J[joints[s][i]]
//              (accumulated set by set, slot by slot: ((0 + w.x*J) + w.y*J) + ...)
//           p' = ((M[0] * p.x + M[1] * p.y) + M[2] * p.z) + M[3]
//           n' = the same sum of the joints' normal matrices K = transpose(inverse(J's 3x3)),
//                applied as (K[0] * n.x + K[1] * n.y) + K[2] * n.z, not normalised
//           t' = M's 3x3 applied to t.xyz the same way, w kept (a tangent is a vector)
// J is the joint's world matrix times its inverse bind matrix, composed in double and
// rounded to float once per pose (jointMatricesOf below); K is computed in double from
// that double matrix. Weights are used as stored: glTF requires them to sum to 1 and
// gsbump does not renormalise (a viewer that did would draw another surface).
//
// Bit-identical on both sides, like the placement: the GLSL is `precise` in this order
// and this file's .cpp is compiled with -ffp-contract=off, so the geometry stage of the
// gs paths sees the floats every CPU path and reference computes here.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>

namespace gsb {

// Four joint indices and their four weights; a vertex may have several sets
// (glTF JOINTS_n / WEIGHTS_n).
struct InfluenceSet {
  std::vector<glm::uvec4> joints;  // one per vertex
  std::vector<glm::vec4> weights;  // one per vertex, each >= 0 and finite
};

// One morph target: deltas per vertex, each array empty when the target lacks it.
struct MorphTarget {
  std::vector<glm::vec3> positions, normals, tangents;
};

// What deforms one mesh, independent of the pose.
struct Deformer {
  std::vector<InfluenceSet> influences;  // empty: not skinned
  std::vector<MorphTarget> targets;      // empty: no morph targets
  bool skinned() const { return !influences.empty(); }
};

// The pose one draw is deformed by.
struct DrawPose {
  std::vector<glm::mat4> joints;        // J per joint of the skin (empty: not skinned)
  std::vector<glm::mat3> jointNormals;  // K per joint
  std::vector<float> weights;           // one per morph target (missing ones count 0)
};

// J = jointWorld * inverseBind in double, rounded to float; K from the double J.
void jointMatricesOf(const std::vector<glm::dmat4>& jointWorld, const std::vector<glm::dmat4>& inverseBind, DrawPose& pose);

// GLSL: morphed3(), skinMatrix(), skinNormalMatrix(), skinnedPosition(), skinnedVector().
glm::vec3 morphed3(glm::vec3 base, const std::vector<MorphTarget>& targets, const std::vector<float>& weights,
                   std::vector<glm::vec3> MorphTarget::*attribute, std::size_t vertex);
glm::mat4 skinMatrix(const Deformer& d, const DrawPose& pose, std::size_t vertex);
glm::mat3 skinNormalMatrix(const Deformer& d, const DrawPose& pose, std::size_t vertex);
glm::vec3 skinnedPosition(glm::vec3 p, const glm::mat4& m);
glm::vec3 skinnedVector(glm::vec3 v, const glm::mat3& m);

// The mesh as drawn in this pose: positions and normals morphed, then skinned when the
// deformer is; texcoords and indices unchanged. Preconditions: checkDeformer(d, mesh)
// is empty and pose.joints covers every joint index the influences use.
Mesh deformMesh(const Mesh& mesh, const Deformer& d, const DrawPose& pose);

// One tangent (xyz, w) of `vertex` carried by the pose, as deformTangents does.
glm::vec4 carriedTangent(glm::vec4 tangent, const Deformer& d, const DrawPose& pose, std::size_t vertex);

// Tangents (xyz, w) carried by the same pose: morphed by the targets' tangent deltas
// (a target without them leaves the tangent as it is), then by M's 3x3; w unchanged.
std::vector<glm::vec4> deformTangents(const std::vector<glm::vec4>& tangents, const Deformer& d, const DrawPose& pose);

// Empty when `d` fits `mesh` (every array one entry per vertex, weights finite and
// >= 0), else the first thing wrong ("influence set 1 weights: vertex 7 weight is -0.5").
// `jointCount` > 0 also checks every joint index against it (a zero weight included: the
// shader reads the joint's matrix either way).
std::string checkDeformer(const Deformer& d, const Mesh& mesh, std::size_t jointCount);

}  // namespace gsb

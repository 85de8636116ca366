// Morph targets and skinning (core/deformation.h) against the same sums written out in
// double here: the float results differ from them only by float rounding, and the
// normal goes through each joint's inverse transpose, not its matrix.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/deformation.h>
#include <gsbump/core/method_tangents.h>
#include <gsbump/core/mikktspace.h>

namespace gsb {
namespace {

Mesh triangle() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.texcoords = {{0, 0}, {1, 0}, {0, 1}};
  m.indices = {0, 1, 2};
  return m;
}

glm::dmat4 trs(glm::dvec3 t, double degreesZ, glm::dvec3 s) {
  const double a = degreesZ * 3.14159265358979323846 / 180.0;
  glm::dmat4 r(1.0);
  r[0] = {std::cos(a), std::sin(a), 0, 0};
  r[1] = {-std::sin(a), std::cos(a), 0, 0};
  glm::dmat4 m = r;
  for (int c = 0; c < 3; ++c) m[c] *= s[c];
  m[3] = glm::dvec4(t, 1);
  return m;
}

TEST(Deformation, MorphAddsWeightedDeltasInOrder) {
  Mesh m = triangle();
  Deformer d;
  d.targets.resize(2);
  d.targets[0].positions = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
  d.targets[1].positions = {{1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  d.targets[1].normals = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  DrawPose pose;
  pose.weights = {0.5f, 0.25f};
  const Mesh out = deformMesh(m, d, pose);
  EXPECT_EQ(out.positions[0], glm::vec3(0.25f, 0, 0.5f));
  EXPECT_EQ(out.positions[2], glm::vec3(0, 1, 1.5f));
  EXPECT_EQ(out.normals[1], glm::vec3(0.25f, 0, 1));
  EXPECT_EQ(out.texcoords, m.texcoords);
  EXPECT_EQ(out.indices, m.indices);
  // Weights of zero leave the mesh exactly as stored.
  pose.weights = {0.0f, 0.0f};
  EXPECT_EQ(deformMesh(m, d, pose).positions, m.positions);
}

TEST(Deformation, SkinnedPositionsAndNormalsMatchADoubleComputation) {
  Mesh m = triangle();
  Deformer d;
  d.influences.resize(2);
  d.influences[0].joints = {{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 1, 2, 0}};
  d.influences[0].weights = {{0.75f, 0.25f, 0, 0}, {1, 0, 0, 0}, {0.25f, 0.25f, 0.25f, 0}};
  d.influences[1].joints = {{0, 0, 0, 0}, {0, 0, 0, 0}, {2, 0, 0, 0}};
  d.influences[1].weights = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0.25f, 0, 0, 0}};  // a second set: JOINTS_1/WEIGHTS_1
  const std::vector<glm::dmat4> world = {trs({0, 0, 0}, 0, {1, 1, 1}), trs({0.5, 1, 0}, 30, {2, 0.5, 1}), trs({-1, 0, 2}, -75, {1, 1, 3})};
  const std::vector<glm::dmat4> bind = {glm::dmat4(1.0), glm::inverse(trs({0, 1, 0}, 0, {1, 1, 1})), glm::dmat4(1.0)};
  DrawPose pose;
  jointMatricesOf(world, bind, pose);
  ASSERT_EQ(checkDeformer(d, m, 3), "");
  const Mesh out = deformMesh(m, d, pose);
  for (std::size_t v = 0; v < 3; ++v) {
    glm::dvec3 p(0.0), n(0.0);
    for (const InfluenceSet& s : d.influences)
      for (int i = 0; i < 4; ++i) {
        const glm::dmat4 j = world[s.joints[v][i]] * bind[s.joints[v][i]];
        p += double(s.weights[v][i]) * glm::dvec3(j * glm::dvec4(glm::dvec3(m.positions[v]), 1.0));
        n += double(s.weights[v][i]) * (glm::transpose(glm::inverse(glm::dmat3(j))) * glm::dvec3(m.normals[v]));
      }
    // Float rounding of a sum of at most 8 products of magnitude <= 6: a few ulps of 6.
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out.positions[v][c], p[c], 1e-5) << v << " " << c;
      EXPECT_NEAR(out.normals[v][c], n[c], 1e-5) << v << " " << c;
    }
  }
  // With every vertex on one joint of non-uniform scale, the skinned normal stays
  // perpendicular to the skinned triangle (the joint's matrix applied to n would not:
  // the fault a normal skinned like a position is).
  Mesh tilted = triangle();
  tilted.normals.assign(3, glm::normalize(glm::vec3(0.3f, 0.4f, 1)));
  tilted.positions = {{0, 0, 0}, {1, 0, -0.3f}, {0, 1, -0.4f}};
  Deformer one;
  one.influences.resize(1);
  one.influences[0].joints.assign(3, glm::uvec4(1, 0, 0, 0));
  one.influences[0].weights.assign(3, glm::vec4(1, 0, 0, 0));
  const Mesh sk = deformMesh(tilted, one, pose);
  const glm::dvec3 n1 = glm::normalize(glm::dvec3(sk.normals[1]));
  for (int e : {1, 2}) {
    const glm::dvec3 edge = glm::normalize(glm::dvec3(sk.positions[std::size_t(e)]) - glm::dvec3(sk.positions[0]));
    EXPECT_NEAR(glm::dot(n1, edge), 0.0, 1e-6) << e;
    const glm::dvec3 wrong = glm::normalize(glm::dmat3(pose.joints[1]) * glm::dvec3(tilted.normals[1]));
    EXPECT_GT(std::abs(glm::dot(wrong, edge)), 0.05) << e;
  }
}

TEST(Deformation, TangentsMorphThenFollowTheSkinAsVectors) {
  Mesh m = triangle();
  Deformer d;
  d.influences.resize(1);
  d.influences[0].joints.assign(3, glm::uvec4(0));
  d.influences[0].weights.assign(3, glm::vec4(1, 0, 0, 0));
  d.targets.resize(1);
  d.targets[0].tangents = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  DrawPose pose;
  jointMatricesOf({trs({3, 4, 5}, 90, {2, 2, 2})}, {glm::dmat4(1.0)}, pose);
  pose.weights = {1.0f};
  const std::vector<glm::vec4> t = deformTangents({{1, 0, 0, -1}, {1, 0, 0, 1}, {1, 0, 0, 1}}, d, pose);
  // (1, 1, 0) turned 90 degrees about z and doubled, w kept, translation not applied.
  EXPECT_NEAR(t[0].x, -2.0f, 1e-6f);
  EXPECT_NEAR(t[0].y, 2.0f, 1e-6f);
  EXPECT_EQ(t[0].z, 0.0f);
  EXPECT_EQ(t[0].w, -1.0f);
  // A target without tangent deltas leaves the tangent unchanged before skinning.
  d.targets[0].tangents.clear();
  EXPECT_NEAR(deformTangents({{1, 0, 0, 1}}, d, pose)[0].y, 2.0f, 1e-6f);
}

// mikk-carried's tangents: MikkTSpace of the bind shape, each corner carried by
// carriedTangent (the per-vertex skin matrices made once are the same operations).
TEST(Deformation, CarriedMikkTangentsAreTheBindFramesCarriedCornerByCorner) {
  Mesh m = triangle();
  Deformer d;
  d.influences.resize(1);
  d.influences[0].joints = {{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}};
  d.influences[0].weights = {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}, {0.25f, 0.75f, 0, 0}};
  d.targets.resize(1);
  d.targets[0].tangents = {{0, 0.5f, 0}, {0, 0, 0.25f}, {0.1f, 0, 0}};
  DrawPose pose;
  jointMatricesOf({trs({0, 0, 0}, 10, {1, 1, 1}), trs({1, 0, 0}, 70, {1.5, 1, 1})}, {glm::dmat4(1.0), glm::dmat4(1.0)}, pose);
  pose.weights = {0.6f};
  const MethodTangents carried = carriedMikkTangents(m, &d, &pose, glm::mat4(1.0f));
  std::vector<std::uint8_t> flags;
  const std::vector<glm::vec4> bind = mikkTangents(m, &flags);
  ASSERT_EQ(carried.tangents.size(), bind.size());
  for (std::size_t c = 0; c < bind.size(); ++c) EXPECT_EQ(carried.tangents[c], carriedTangent(bind[c], d, pose, m.indices[c])) << c;
  // At rest (no pose) they are MikkTSpace's own.
  const MethodTangents rest = carriedMikkTangents(m, nullptr, nullptr, glm::mat4(1.0f));
  for (std::size_t c = 0; c < bind.size(); ++c) EXPECT_EQ(rest.tangents[c], bind[c]) << c;
}

TEST(Deformation, CheckNamesTheBadWeightAndTheJointPastTheSkin) {
  Mesh m = triangle();
  Deformer d;
  d.influences.resize(1);
  d.influences[0].joints = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 4, 0, 0}};
  d.influences[0].weights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  EXPECT_EQ(checkDeformer(d, m, 2), "influence set 0 joints: vertex 2 uses joint 4, but the skin has 2");
  EXPECT_EQ(checkDeformer(d, m, 5), "");
  d.influences[0].weights[1].y = NAN;
  EXPECT_EQ(checkDeformer(d, m, 5), "influence set 0 weights: vertex 1 weight 1 is NaN (must be finite and >= 0)");
}

}  // namespace
}  // namespace gsb
